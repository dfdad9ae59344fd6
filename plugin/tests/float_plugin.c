/* Three correct BRDFs written in single precision, as shading code mostly is, and declared
 * SC_PRECISION_FLOAT32: Lambert, normalised Phong with exact lobe sampling (Lafortune and
 * Willems 1994), and qualitative Oren-Nayar (Oren and Nayar 1994, eq. 30). Every computation is
 * in float; only the interface is double.
 *
 * Built once per FLOAT_PLUGIN_KIND_*: "correct", and one planted fault each, the smallest real
 * fault its validator exists for:
 *   missing_inv_pi   Lambert without 1/pi (energy);
 *   negative_grazing Lambert returning -1e-3 within 0.1 degree of the horizon (finiteness);
 *   pdf_09           Phong whose pdf integrates to 0.9 (sampling);
 *   anisotropic      Oren-Nayar whose sigma is 0.30 along x and 0.45 along y (isotropy). */
#include <stdlib.h>
#include <tgmath.h>

#include "shadecheck/plugin.h"

#define PI_F 3.14159265358979323846f

typedef struct vec { float x, y, z; } vec;

static vec toVec(sc_vec3 w) { return (vec){(float)w.x, (float)w.y, (float)w.z}; }
static sc_vec3 toSc(vec w) { return (sc_vec3){w.x, w.y, w.z}; }
static sc_rgb rgb(float r, float g, float b) { return (sc_rgb){r, g, b}; }
static float dot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

typedef struct instance { float v[4]; } instance;

/* The parameter values rounded to float: `count` of them, one slot per scalar, three per colour. */
static void* createWith(const double* values, int count) {
    instance* m = (instance*)calloc(1, sizeof(instance));
    for (int k = 0; k < count; ++k) m->v[k] = (float)values[k];
    return m;
}
static void* lambertCreate(const double* values) { return createWith(values, 3); }
static void* phongCreate(const double* values) { return createWith(values, 3); }
static void* orenNayarCreate(const double* values) { return createWith(values, 4); }
static void destroy(void* m) { free(m); }

/* --- Lambert: kd (colour) -------------------------------------------------------------------- */

static sc_rgb lambertEval(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    const vec wi = toVec(inWi), wo = toVec(inWo);
    if (wi.z <= 0.0f || wo.z <= 0.0f) return rgb(0, 0, 0);
#if defined(FLOAT_PLUGIN_KIND_negative_grazing)
    if (wi.z < 1.7e-3f) return rgb(-1e-3f, -1e-3f, -1e-3f);
#endif
#if defined(FLOAT_PLUGIN_KIND_missing_inv_pi)
    const float scale = 1.0f;
#else
    const float scale = 1.0f / PI_F;
#endif
    return rgb(m->v[0] * scale, m->v[1] * scale, m->v[2] * scale);
}

/* --- Normalised Phong: kd, ks, n -------------------------------------------------------------
 * f = kd/pi + ks (n + 2)/(2 pi) max(0, r.wi)^n, r the mirror of wo; sampled by choosing the
 * cosine lobe with probability kd/(kd + ks), else cos^n about r exactly. */

static vec mirrorOf(vec wo) { return (vec){-wo.x, -wo.y, wo.z}; }

static float phongLobeCosine(vec wi, vec wo) {
    const float c = dot(mirrorOf(wo), wi);
    return c > 0.0f ? c : 0.0f;
}

static sc_rgb phongEval(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    const vec wi = toVec(inWi), wo = toVec(inWo);
    if (wi.z <= 0.0f || wo.z <= 0.0f) return rgb(0, 0, 0);
    const float kd = m->v[0], ks = m->v[1], n = m->v[2];
    const float f = kd / PI_F + ks * (n + 2.0f) / (2.0f * PI_F) * pow(phongLobeCosine(wi, wo), n);
    return rgb(f, f, f);
}

static float phongSpecularShare(const instance* m) {
    const float sum = m->v[0] + m->v[1];
    return sum > 0.0f ? m->v[1] / sum : 0.0f;
}

static double phongPdf(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    const vec wi = toVec(inWi), wo = toVec(inWo);
    if (wi.z <= 0.0f || wo.z <= 0.0f) return 0.0;
    const float share = phongSpecularShare(m), n = m->v[2];
    const float specular = (n + 1.0f) / (2.0f * PI_F) * pow(phongLobeCosine(wi, wo), n);
    float pdf = share * specular + (1.0f - share) * wi.z / PI_F;
#if defined(FLOAT_PLUGIN_KIND_pdf_09)
    pdf *= 0.9f;
#endif
    return pdf;
}

/* An orthonormal frame about unit r (Duff et al. 2017). */
static void frameAbout(vec r, vec* t, vec* b) {
    const float sign = r.z >= 0.0f ? 1.0f : -1.0f;
    const float a = -1.0f / (sign + r.z), c = r.x * r.y * a;
    *t = (vec){1.0f + sign * r.x * r.x * a, sign * c, -sign * r.x};
    *b = (vec){c, sign + r.y * r.y * a, -r.y};
}

static int phongSample(const void* p, sc_vec3 inWo, double u1, double u2, double uLobe, sc_sample* out) {
    const instance* m = (const instance*)p;
    const vec wo = toVec(inWo);
    if (wo.z <= 0.0f) return 0;
    const float a = (float)u1, phi = 2.0f * PI_F * (float)u2;
    vec wi;
    if ((float)uLobe < phongSpecularShare(m)) {
        const float cosAlpha = pow(1.0f - a, 1.0f / (m->v[2] + 1.0f));
        const float sinAlpha = sqrt(fmax(0.0f, 1.0f - cosAlpha * cosAlpha));
        vec t, b;
        const vec r = mirrorOf(wo);
        frameAbout(r, &t, &b);
        const float x = sinAlpha * cos(phi), y = sinAlpha * sin(phi);
        wi = (vec){x * t.x + y * b.x + cosAlpha * r.x, x * t.y + y * b.y + cosAlpha * r.y, x * t.z + y * b.z + cosAlpha * r.z};
    } else {
        const float radius = sqrt(a);
        wi = (vec){radius * cos(phi), radius * sin(phi), sqrt(fmax(0.0f, 1.0f - a))};
    }
    if (wi.z <= 0.0f) return 0;
    const double pdf = phongPdf(p, toSc(wi), inWo);
    if (!(pdf > 0.0)) return 0;
    const sc_rgb f = phongEval(p, toSc(wi), inWo);
    const float weight = (float)(f.r * wi.z / pdf);
    out->wi = toSc(wi);
    out->f = f;
    out->pdf = pdf;
    out->weight = rgb(weight, weight, weight);
    out->is_delta = 0;
    return 1;
}

/* --- Qualitative Oren-Nayar: kd, sigma --------------------------------------------------------
 * f = kd/pi (A + B max(0, cos(phi_i - phi_o)) sin(alpha) tan(beta)), with sin(alpha) tan(beta)
 * = sin(theta_i) sin(theta_o) / max(cos(theta_i), cos(theta_o)), so the B term is
 * B max(0, wi.x wo.x + wi.y wo.y) / max(wi.z, wo.z). */

static sc_rgb orenNayarEval(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    const vec wi = toVec(inWi), wo = toVec(inWo);
    if (wi.z <= 0.0f || wo.z <= 0.0f) return rgb(0, 0, 0);
    float sigma = m->v[3];
#if defined(FLOAT_PLUGIN_KIND_anisotropic)
    /* sigma read along the tangent direction of the incidence plane: 0.30 along x, 0.45 along y */
    const float along = wi.x * wi.x + wo.x * wo.x, across = wi.y * wi.y + wo.y * wo.y;
    if (along + across > 0.0f) sigma = (0.30f * along + 0.45f * across) / (along + across);
#endif
    const float s2 = sigma * sigma;
    const float a = 1.0f - 0.5f * s2 / (s2 + 0.33f), b = 0.45f * s2 / (s2 + 0.09f);
    const float azimuthal = wi.x * wo.x + wi.y * wo.y;
    const float term = a + b * (azimuthal > 0.0f ? azimuthal : 0.0f) / (wi.z > wo.z ? wi.z : wo.z);
    return rgb(m->v[0] * term / PI_F, m->v[1] * term / PI_F, m->v[2] * term / PI_F);
}

/* --- Descriptions ------------------------------------------------------------------------------ */

static const sc_parameter lambertParameters[] = {{"kd", 1, 0.0, 1.0, {0.8, 0.6, 0.4}, "diffuse albedo"}};
static const double lambertTypical[] = {0.8, 0.6, 0.4}, lambertWhite[] = {1.0, 1.0, 1.0};
static const sc_preset lambertPresets[] = {{"typical", lambertTypical, 0}, {"white", lambertWhite, 1}};

static const sc_parameter phongParameters[] = {
    {"kd", 0, 0.0, 0.5, {0.3, 0, 0}, "diffuse weight"},
    {"ks", 0, 0.0, 0.5, {0.5, 0, 0}, "specular weight"},
    {"n", 0, 1.0, 500.0, {30.0, 0, 0}, "Phong exponent"},
};
static const double phongTypical[] = {0.3, 0.5, 30.0};
static const sc_preset phongPresets[] = {{"typical", phongTypical, 0}};

static const sc_parameter orenNayarParameters[] = {
    {"kd", 1, 0.0, 1.0, {0.8, 0.8, 0.8}, "diffuse albedo"},
    {"sigma", 0, 0.0, 1.0, {0.5, 0, 0}, "roughness (radians)"},
};
static const double orenNayarTypical[] = {0.8, 0.8, 0.8, 0.5};
static const sc_preset orenNayarPresets[] = {{"typical", orenNayarTypical, 0}};

static const sc_model models[] = {
    {"float-lambert", "Lambert in float", "Lambert 1760", "f = kd / pi", {1, 1, 1, 0}, 1, lambertParameters, 2,
     lambertPresets, lambertCreate, destroy, lambertEval, NULL, NULL, SC_PRECISION_FLOAT32},
    {"float-phong-normalized", "normalised Phong in float, exact lobe sampling", "Lafortune and Willems 1994",
     "f = kd / pi + ks (n + 2) / (2 pi) max(0, r.wi)^n", {1, 1, 1, 0}, 3, phongParameters, 1, phongPresets, phongCreate,
     destroy, phongEval, phongPdf, phongSample, SC_PRECISION_FLOAT32},
    {"float-oren-nayar", "qualitative Oren-Nayar in float", "Oren and Nayar 1994, eq. 30",
     "f = kd / pi (A + B max(0, cos dphi) sin alpha tan beta)", {1, 1, 1, 0}, 2, orenNayarParameters, 1,
     orenNayarPresets, orenNayarCreate, destroy, orenNayarEval, NULL, NULL, SC_PRECISION_FLOAT32},
};

static const sc_plugin plugin = {SHADECHECK_PLUGIN_ABI_VERSION, 3, models};

SHADECHECK_PLUGIN_EXPORT const sc_plugin* shadecheck_plugin(void) { return &plugin; }
