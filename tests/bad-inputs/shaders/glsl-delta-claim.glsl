vec3 eval(vec3 wi, vec3 wo) { return vec3(0.31830988); }
