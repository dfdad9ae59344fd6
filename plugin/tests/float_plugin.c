/* Three correct BRDFs written in single or half precision, as shading code mostly is, and
 * declared so: Lambert, normalised Phong with exact lobe sampling (Lafortune and Willems 1994),
 * and qualitative Oren-Nayar (Oren and Nayar 1994, eq. 30). Every computation is in `real`
 * (float, or _Float16 when FLOAT_PLUGIN_HALF is defined: binary16 values, each expression
 * evaluated in at least half precision as GLSL's mediump allows); only the interface is double.
 *
 * Built once per FLOAT_PLUGIN_KIND_*: "correct", and one planted fault each, the smallest real
 * fault its validator exists for:
 *   missing_inv_pi   Lambert without 1/pi (energy);
 *   negative_grazing Lambert returning -1e-3 within 0.1 degree of the horizon (finiteness);
 *   pdf_09           Phong whose pdf integrates to 0.9 (sampling);
 *   anisotropic      Oren-Nayar whose sigma is 0.30 along x and 0.45 along y (isotropy);
 *   asymmetric       Lambert scaled by 1 + 0.02 cos(theta_i), a 2% asymmetry (reciprocity). */
#include <math.h>
#include <stdlib.h>

#include "shadecheck/plugin.h"

#if defined(FLOAT_PLUGIN_HALF)
typedef _Float16 real;
#define PLUGIN_PRECISION SC_PRECISION_FLOAT16
#define MODEL_NAME(name) "half-" name
#define REAL_MAX 65504.0f
#else
typedef float real;
#define PLUGIN_PRECISION SC_PRECISION_FLOAT32
#define MODEL_NAME(name) "float-" name
#define REAL_MAX 3.40282347e38f
#endif

#define PI_R ((real)3.14159265358979323846f)

/* The library functions in float, rounded to real (a GPU's half transcendentals are as good). */
static real realSqrt(real x) { return (real)sqrtf((float)x); }
static real realCos(real x) { return (real)cosf((float)x); }
static real realSin(real x) { return (real)sinf((float)x); }
static real realMax(real a, real b) { return a > b ? a : b; }
/* x/y capped at the largest finite real, as half shading code caps what its format cannot hold. */
static real realRatioSaturated(real x, real y) {
    const float ratio = (float)x / (float)y;
    return (real)(ratio < REAL_MAX ? ratio : REAL_MAX);
}
static real realExp(real x) { return (real)expf((float)x); }
static real realExpm1(real x) { return (real)expm1f((float)x); }
static real realLog1p(real x) { return (real)log1pf((float)x); }

typedef struct vec { real x, y, z; } vec;

static vec toVec(sc_vec3 w) { return (vec){(real)w.x, (real)w.y, (real)w.z}; }
static sc_vec3 toSc(vec w) { return (sc_vec3){w.x, w.y, w.z}; }
static sc_rgb rgb(real r, real g, real b) { return (sc_rgb){r, g, b}; }
static real dot(vec a, vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

typedef struct instance { real v[4]; } instance;

/* The parameter values rounded to real: `count` of them, one slot per scalar, three per colour. */
static void* createWith(const double* values, int count) {
    instance* m = (instance*)calloc(1, sizeof(instance));
    for (int k = 0; k < count; ++k) m->v[k] = (real)values[k];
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
    if (wi.z <= 0 || wo.z <= 0) return rgb(0, 0, 0);
#if defined(FLOAT_PLUGIN_KIND_negative_grazing)
    if (wi.z < (real)1.7e-3f) return rgb((real)-1e-3f, (real)-1e-3f, (real)-1e-3f);
#endif
#if defined(FLOAT_PLUGIN_KIND_missing_inv_pi)
    const real scale = 1;
#elif defined(FLOAT_PLUGIN_KIND_asymmetric)
    const real scale = ((real)1 + (real)0.02f * wi.z) / PI_R;
#else
    const real scale = (real)1 / PI_R;
#endif
    return rgb(m->v[0] * scale, m->v[1] * scale, m->v[2] * scale);
}

/* --- Normalised Phong: kd, ks, n -------------------------------------------------------------
 * f = kd/pi + ks (n + 2)/(2 pi) max(0, r.wi)^n, r the mirror of wo; sampled by choosing the
 * cosine lobe with probability kd/(kd + ks), else cos^n about r exactly. */

static vec mirrorOf(vec wo) { return (vec){-wo.x, -wo.y, wo.z}; }

static real phongLobeCosine(vec wi, vec wo) {
    const real c = dot(mirrorOf(wo), wi);
    return c > (real)0 ? c : (real)0;
}

/* max(0, r.wi)^n formed from 1 - r.wi = |r - wi|^2 / 2, which keeps its bits near the peak where
 * r.wi itself rounds to 1 (in half, 1 - cos is held only to 2^-11 there). */
static real phongLobe(vec wi, vec wo, real n) {
    if (phongLobeCosine(wi, wo) <= (real)0) return 0;
    const vec r = mirrorOf(wo), d = {r.x - wi.x, r.y - wi.y, r.z - wi.z};
    const real oneMinusCos = realMax((real)0, (real)0.5f * dot(d, d));
    return oneMinusCos < (real)1 ? realExp(n * realLog1p(-oneMinusCos)) : (real)0;
}

static sc_rgb phongEval(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    const vec wi = toVec(inWi), wo = toVec(inWo);
    if (wi.z <= (real)0 || wo.z <= (real)0) return rgb(0, 0, 0);
    const real kd = m->v[0], ks = m->v[1], n = m->v[2];
    const real f = kd / PI_R + ks * (n + (real)2) / ((real)2 * PI_R) * phongLobe(wi, wo, n);
    return rgb(f, f, f);
}

static real phongSpecularShare(const instance* m) {
    const real sum = m->v[0] + m->v[1];
    return sum > (real)0 ? m->v[1] / sum : (real)0;
}

static double phongPdf(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    const vec wi = toVec(inWi), wo = toVec(inWo);
    if (wi.z <= (real)0 || wo.z <= (real)0) return 0.0;
    const real share = phongSpecularShare(m), n = m->v[2];
    const real specular = (n + (real)1) / ((real)2 * PI_R) * phongLobe(wi, wo, n);
    real pdf = share * specular + ((real)1 - share) * wi.z / PI_R;
#if defined(FLOAT_PLUGIN_KIND_pdf_09)
    pdf *= (real)0.9f;
#endif
    return pdf;
}

/* An orthonormal frame about unit r (Duff et al. 2017). */
static void frameAbout(vec r, vec* t, vec* b) {
    const real sign = r.z >= (real)0 ? (real)1 : -(real)1;
    const real a = -(real)1 / (sign + r.z), c = r.x * r.y * a;
    *t = (vec){(real)1 + sign * r.x * r.x * a, sign * c, -sign * r.x};
    *b = (vec){c, sign + r.y * r.y * a, -r.y};
}

static int phongSample(const void* p, sc_vec3 inWo, double u1, double u2, double uLobe, sc_sample* out) {
    const instance* m = (const instance*)p;
    const vec wo = toVec(inWo);
    if (wo.z <= (real)0) return 0;
    const real a = (real)u1, phi = (real)2 * PI_R * (real)u2;
    vec wi;
    if ((real)uLobe < phongSpecularShare(m)) {
        /* cos = (1 - a)^(1/(n+1)) = e^t; sin^2 = -expm1(2t) keeps its bits where cos rounds to 1 */
        const real exponent = realLog1p(-a) / (m->v[2] + (real)1);
        const real cosAlpha = realExp(exponent), sinAlpha = realSqrt(realMax((real)0, -realExpm1((real)2 * exponent)));
        vec t, b;
        const vec r = mirrorOf(wo);
        frameAbout(r, &t, &b);
        const real x = sinAlpha * realCos(phi), y = sinAlpha * realSin(phi);
        wi = (vec){x * t.x + y * b.x + cosAlpha * r.x, x * t.y + y * b.y + cosAlpha * r.y, x * t.z + y * b.z + cosAlpha * r.z};
    } else {
        const real radius = realSqrt(a);
        wi = (vec){radius * realCos(phi), radius * realSin(phi), realSqrt(realMax((real)0, (real)1 - a))};
    }
    if (wi.z <= (real)0) return 0;
    const double pdf = phongPdf(p, toSc(wi), inWo);
    if (!(pdf > 0.0)) return 0;
    const sc_rgb f = phongEval(p, toSc(wi), inWo);
    const real weight = (real)(f.r * wi.z / pdf);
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
    if (wi.z <= (real)0 || wo.z <= (real)0) return rgb(0, 0, 0);
    real sigma = m->v[3];
#if defined(FLOAT_PLUGIN_KIND_anisotropic)
    /* sigma read along the tangent direction of the incidence plane: 0.30 along x, 0.45 along y */
    const real along = wi.x * wi.x + wo.x * wo.x, across = wi.y * wi.y + wo.y * wo.y;
    if (along + across > (real)0) sigma = ((real)0.30f * along + (real)0.45f * across) / (along + across);
#endif
    const real s2 = sigma * sigma;
    const real a = (real)1 - (real)0.5f * s2 / (s2 + (real)0.33f), b = (real)0.45f * s2 / (s2 + (real)0.09f);
    const real azimuthal = wi.x * wo.x + wi.y * wo.y;
    /* B·cos(dphi)·sin·sin/max(cos) grows without bound as both directions graze: saturated. */
    const real grazing = realRatioSaturated(b * (azimuthal > (real)0 ? azimuthal : (real)0), wi.z > wo.z ? wi.z : wo.z);
    const real term = realRatioSaturated(a + grazing, PI_R);
    return rgb(m->v[0] * term, m->v[1] * term, m->v[2] * term);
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
    {MODEL_NAME("lambert"), "Lambert in float or half", "Lambert 1760", "f = kd / pi", {1, 1, 1, 0}, 1, lambertParameters, 2,
     lambertPresets, lambertCreate, destroy, lambertEval, NULL, NULL, PLUGIN_PRECISION},
    {MODEL_NAME("phong-normalized"), "normalised Phong in float or half, exact lobe sampling", "Lafortune and Willems 1994",
     "f = kd / pi + ks (n + 2) / (2 pi) max(0, r.wi)^n", {1, 1, 1, 0}, 3, phongParameters, 1, phongPresets, phongCreate,
     destroy, phongEval, phongPdf, phongSample, PLUGIN_PRECISION},
    {MODEL_NAME("oren-nayar"), "qualitative Oren-Nayar in float or half", "Oren and Nayar 1994, eq. 30",
     "f = kd / pi (A + B max(0, cos dphi) sin alpha tan beta)", {1, 1, 1, 0}, 2, orenNayarParameters, 1,
     orenNayarPresets, orenNayarCreate, destroy, orenNayarEval, NULL, NULL, PLUGIN_PRECISION},
};

static const sc_plugin plugin = {SHADECHECK_PLUGIN_ABI_VERSION, 3, models};

SHADECHECK_PLUGIN_EXPORT const sc_plugin* shadecheck_plugin(void) { return &plugin; }
