// GGX microfacet BRDF (Walter et al. 2007, eq. 33) with height-correlated Smith masking
// (Heitz 2014, eq. 99) and Schlick's Fresnel, sampled by its visible normals (Heitz 2018, JCGT
// 7(4)): examples/glsl/ggx.glsl in HLSL, as a DirectX renderer writes it, compiled by glslang's
// HLSL front end. Parameters, presets and claims: ggx.json beside this file.
// Validate:  shadecheck validate --hlsl examples/hlsl/ggx.hlsl

static const float PI = 3.14159265358979323846;

// sqrt(mu^2 + alpha^2 sin^2): Smith's Lambda is (r - mu) / (2 mu).
float smithRoot(float alpha, float3 w)
{
    return sqrt(w.z * w.z + alpha * alpha * (w.x * w.x + w.y * w.y));
}

// D = alpha^2 / (pi s^2), s = sin^2 + alpha^2 cos^2, as (alpha / s)^2 / pi.
float distribution(float alpha, float3 h)
{
    float s = h.x * h.x + h.y * h.y + alpha * alpha * h.z * h.z;
    float k = alpha / s;
    return k * k / PI;
}

float3 eval(float3 wi, float3 wo)
{
    if (wi.z <= 0.0 || wo.z <= 0.0)
        return float3(0.0, 0.0, 0.0);
    float3 h = normalize(wi + wo);
    float alpha = roughness * roughness;
    // G2 / (4 cos_i cos_o) = 1/2 / (r_i cos_o + r_o cos_i).
    float visibility = 0.5 / (smithRoot(alpha, wi) * wo.z + smithRoot(alpha, wo) * wi.z);
    float c = 1.0 - min(dot(wi, h), 1.0);
    float3 F = f0 + (1.0 - f0) * (c * c * c * c * c);
    return distribution(alpha, h) * visibility * F;
}

// The density of sampleBrdf's directions: D(h) / (2 (r_o + cos_o)) (see ../glsl/ggx.glsl).
float pdf(float3 wi, float3 wo)
{
    if (wi.z <= 0.0 || wo.z <= 0.0)
        return 0.0;
    float3 h = normalize(wi + wo);
    if (dot(wo, h) <= 0.0)
        return 0.0;
    float alpha = roughness * roughness;
    return distribution(alpha, h) / (2.0 * (smithRoot(alpha, wo) + wo.z));
}

// Heitz 2018, section 4 and appendix A.
bool sampleBrdf(float2 u, float3 wo, out float3 wi, out float density)
{
    wi = float3(0.0, 0.0, 0.0);
    density = 0.0;
    if (wo.z <= 0.0)
        return false;
    float alpha = roughness * roughness;
    float3 v = normalize(float3(alpha * wo.x, alpha * wo.y, wo.z));
    float lengthSquared = v.x * v.x + v.y * v.y;
    float3 t1 = lengthSquared > 0.0 ? float3(-v.y, v.x, 0.0) * rsqrt(lengthSquared) : float3(1.0, 0.0, 0.0);
    float3 t2 = cross(v, t1);
    float r = sqrt(u.x);
    float phi = 2.0 * PI * u.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5 * (1.0 + v.z);
    p2 = (1.0 - s) * sqrt(max(0.0, 1.0 - p1 * p1)) + s * p2;
    float3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * v;
    float3 h = normalize(float3(alpha * nh.x, alpha * nh.y, max(nh.z, 0.0)));
    wi = reflect(-wo, h);
    density = pdf(wi, wo);
    return wi.z > 0.0 && density > 0.0;
}
