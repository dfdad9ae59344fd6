// Defines f under another name: the convention's eval is missing.
vec3 brdf(vec3 wi, vec3 wo)
{
    return vec3(1.0 / 3.14159265);
}
