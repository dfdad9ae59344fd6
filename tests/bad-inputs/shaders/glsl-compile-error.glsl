#version 450
// The #version line is the user's first line; the error is on line 5 of this file.
vec3 eval(vec3 wi, vec3 wo)
{
    return vec3(kd * wi.z);
}
