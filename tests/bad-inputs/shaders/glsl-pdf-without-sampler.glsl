vec3 eval(vec3 wi, vec3 wo) { return vec3(0.31830988); }
// A density without the sampler that draws from it.
float pdf(vec3 wi, vec3 wo) { return wi.z / 3.14159265; }
