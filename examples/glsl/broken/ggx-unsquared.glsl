// BROKEN on purpose: ../ggx.glsl with alpha = roughness, the square forgotten. The model is still
// a consistent BRDF with a consistent sampler, so only the differential check against the
// built-in GGX (alpha = roughness^2) finds it:
//   shadecheck validate --glsl examples/glsl/broken/ggx-unsquared.glsl \
//       --reference cook-torrance-ggx-smith-correlated-schlick --map 'alpha=roughness^2'
#version 450

const float PI = 3.14159265358979323846;

// sqrt(mu^2 + alpha^2 sin^2): Smith's Lambda is (r - mu) / (2 mu). The tangential part comes from
// x and y, so that no 1 - cos^2 cancels near the normal.
float smithRoot(float alpha, vec3 w)
{
    return sqrt(w.z * w.z + alpha * alpha * (w.x * w.x + w.y * w.y));
}

// D = alpha^2 / (pi s^2), s = sin^2 + alpha^2 cos^2, as (alpha / s)^2 / pi.
float distribution(float alpha, vec3 h)
{
    float s = h.x * h.x + h.y * h.y + alpha * alpha * h.z * h.z;
    float k = alpha / s;
    return k * k / PI;
}

vec3 eval(vec3 wi, vec3 wo)
{
    if (wi.z <= 0.0 || wo.z <= 0.0)
        return vec3(0.0);
    vec3 h = normalize(wi + wo);
    float alpha = roughness;
    // G2 / (4 cos_i cos_o) = 1/2 / (r_i cos_o + r_o cos_i).
    float visibility = 0.5 / (smithRoot(alpha, wi) * wo.z + smithRoot(alpha, wo) * wi.z);
    float c = 1.0 - min(dot(wi, h), 1.0);
    vec3 F = f0 + (vec3(1.0) - f0) * (c * c * c * c * c);
    return distribution(alpha, h) * visibility * F;
}

// The density of sampleBrdf's directions: the visible normals' G1(wo) D(h) (wo.h) / cos_o times
// the reflection's Jacobian 1 / (4 wo.h), which is D(h) / (2 (r_o + cos_o)) as G1 = 2 cos_o / (r_o + cos_o).
float pdf(vec3 wi, vec3 wo)
{
    if (wi.z <= 0.0 || wo.z <= 0.0)
        return 0.0;
    vec3 h = normalize(wi + wo);
    if (dot(wo, h) <= 0.0)
        return 0.0;
    float alpha = roughness;
    return distribution(alpha, h) / (2.0 * (smithRoot(alpha, wo) + wo.z));
}

// Heitz 2018, section 4 and appendix A: stretch wo to the alpha = 1 configuration, sample the
// projected hemisphere seen from it, unstretch the normal, reflect wo about it.
bool sampleBrdf(vec2 u, vec3 wo, out vec3 wi, out float density)
{
    wi = vec3(0.0);
    density = 0.0;
    if (wo.z <= 0.0)
        return false;
    float alpha = roughness;
    vec3 v = normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
    float lengthSquared = v.x * v.x + v.y * v.y;
    vec3 t1 = lengthSquared > 0.0 ? vec3(-v.y, v.x, 0.0) * inversesqrt(lengthSquared) : vec3(1.0, 0.0, 0.0);
    vec3 t2 = cross(v, t1);
    float r = sqrt(u.x);
    float phi = 2.0 * PI * u.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5 * (1.0 + v.z);
    p2 = (1.0 - s) * sqrt(max(0.0, 1.0 - p1 * p1)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * v;
    vec3 h = normalize(vec3(alpha * nh.x, alpha * nh.y, max(nh.z, 0.0)));
    wi = reflect(-wo, h);
    density = pdf(wi, wo);
    return wi.z > 0.0 && density > 0.0;
}
