vec3 eval(vec3 wi, vec3 wo) { return vec3(kd / 3.14159265); }
