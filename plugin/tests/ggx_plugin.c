/* A GGX microfacet plugin (height-correlated Smith masking, Schlick Fresnel) parameterised by a
 * perceptual roughness r, built once per GGX_PLUGIN_KIND_* for the differential check's tests:
 * "right" uses alpha = r^2 (what --map 'alpha=roughness^2' states), "unsquared" uses alpha = r,
 * and "schlick4" has Schlick's exponent 4 instead of 5. All three are reciprocal, bounded and
 * valid BRDFs; only a comparison with the reference model tells the wrong ones apart.
 * "float32" is "right" computed in single precision, as most shading code is, and declares it;
 * "float32_asymmetric" is that with a 2% asymmetry planted (f scaled by 1 + 0.02 cos_i), the
 * smallest real fault the reciprocity validator exists for. "float16" is "right" in half
 * precision (_Float16), written as careful half shading code is (Filament's mediump GGX: alpha at
 * least 2^-7, D as (alpha/s)^2/pi, the visibility term as one division, f capped at 65504), with
 * roughness from 0.09 so that alpha = r^2 stays above 2^-7; "float16_unsquared" is that with
 * alpha = r. */
#include <math.h>
#include <stdlib.h>

#include "shadecheck/plugin.h"

#if defined(GGX_PLUGIN_KIND_float32) || defined(GGX_PLUGIN_KIND_float32_asymmetric)
typedef float real;
#define GGX_PLUGIN_PRECISION SC_PRECISION_FLOAT32
#define REAL_MAX 3.40282347e38f
#define MIN_ROUGHNESS 0.01
#elif defined(GGX_PLUGIN_KIND_float16) || defined(GGX_PLUGIN_KIND_float16_unsquared)
typedef _Float16 real;
#define GGX_PLUGIN_PRECISION SC_PRECISION_FLOAT16
#define REAL_MAX 65504.0f
#define MIN_ROUGHNESS 0.09
#else
typedef double real;
#define GGX_PLUGIN_PRECISION SC_PRECISION_FLOAT64
#define REAL_MAX 1.7976931348623157e308
#define MIN_ROUGHNESS 0.01
#endif

/* The square root in float (double for double), rounded to real; a GPU's is as good. */
static real realSqrt(real x) { return sizeof(real) == sizeof(double) ? (real)sqrt((double)x) : (real)sqrtf((float)x); }
static real realMin(real a, real b) { return a < b ? a : b; }
static real realMax(real a, real b) { return a > b ? a : b; }

typedef struct instance {
    real alpha;
    real f0[3];
} instance;

static void* create(const double* values) {
    instance* m = (instance*)malloc(sizeof(instance));
#if defined(GGX_PLUGIN_KIND_unsquared) || defined(GGX_PLUGIN_KIND_float16_unsquared)
    m->alpha = (real)values[0];
#else
    m->alpha = (real)(values[0] * values[0]);
#endif
    m->f0[0] = (real)values[1];
    m->f0[1] = (real)values[2];
    m->f0[2] = (real)values[3];
    return m;
}

static void destroy(void* m) { free(m); }

typedef struct vec { real x, y, z; } vec;

static real realAbs(real x) { return x < 0 ? -x : x; }

/* sqrt(mu^2 + alpha^2 sin^2): Smith's Lambda for GGX is (r - mu)/(2 mu) (Heitz 2014, section 5.3). */
static real smithRoot(real alpha, vec w) { return realSqrt(w.z * w.z + alpha * alpha * (w.x * w.x + w.y * w.y)); }

static sc_rgb eval(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    sc_rgb zero = {0, 0, 0};
    const vec wi = {(real)inWi.x, (real)inWi.y, (real)inWi.z}, wo = {(real)inWo.x, (real)inWo.y, (real)inWo.z};
    if (wi.z <= 0 || wo.z <= 0) return zero;
    vec sum = {wi.x + wo.x, wi.y + wo.y, wi.z + wo.z};
    /* Scaled by its largest component before squaring, so that no square underflows in half. */
    real largest = realMax(realMax(realAbs(sum.x), realAbs(sum.y)), realAbs(sum.z));
    if (largest <= 0) return zero;
    vec scaled = {sum.x / largest, sum.y / largest, sum.z / largest};
    real length = largest * realSqrt(scaled.x * scaled.x + scaled.y * scaled.y + scaled.z * scaled.z);
    vec h = {sum.x / length, sum.y / length, sum.z / length};
    real cosThetaD = (real)0.5 * length;
    real alpha = m->alpha;
    /* D = alpha^2 / (pi s^2) with s = sin^2 + alpha^2 cos^2 (Walter et al. 2007, eq. 33), as
     * (alpha/s)^2/pi so that s^2 (alpha^4 at the peak) never underflows. */
    real s = h.x * h.x + h.y * h.y + alpha * alpha * h.z * h.z;
    real k = alpha / s;
    real d = k * k / (real)M_PI;
    /* Height-correlated Smith G over 4 cos_i cos_o (Heitz 2014, eq. 99) = 1/2 / (r_i mu_o + r_o mu_i). */
    real visibility = (real)0.5 / (smithRoot(alpha, wi) * wo.z + smithRoot(alpha, wo) * wi.z);
#if defined(GGX_PLUGIN_KIND_float32_asymmetric)
    visibility *= (real)1 + (real)0.02 * wi.z;
#endif
    real c = (real)1 - realMin(cosThetaD, (real)1);
#if defined(GGX_PLUGIN_KIND_schlick4)
    real power = c * c * c * c;
#else
    real power = c * c * c * c * c;
#endif
    /* D F first (both bounded), the visibility last, so that only a value beyond the format
     * overflows; it is capped at the largest finite one, as half code does. */
    real value[3];
    for (int i = 0; i < 3; ++i)
        value[i] = realMin(d * (m->f0[i] + ((real)1 - m->f0[i]) * power) * visibility, (real)REAL_MAX);
    sc_rgb f = {value[0], value[1], value[2]};
    return f;
}

static const sc_parameter parameters[] = {
    {"roughness", 0, MIN_ROUGHNESS, 1.0, {0.5, 0, 0}, "perceptual roughness r (alpha = r^2)"},
    {"f0", 1, 0.0, 1.0, {0.9, 0.6, 0.3}, "reflectance at normal incidence"},
};
static const double typicalValues[] = {0.5, 0.9, 0.6, 0.3};
static const double smoothValues[] = {0.2, 0.9, 0.6, 0.3};
static const sc_preset presets[] = {
    {"typical", typicalValues, 0},
    {"smooth", smoothValues, 0},
};

static const sc_model models[] = {{
    "ggx-plugin",
    "GGX test plugin (perceptual roughness)",
    "Walter et al. 2007; Heitz 2014; Schlick 1994",
    "f = D G2 F / (4 cos_i cos_o), alpha = roughness^2",
    {1, 1, 1, 0},
    2,
    parameters,
    2,
    presets,
    create,
    destroy,
    eval,
    NULL,
    NULL,
    GGX_PLUGIN_PRECISION,
}};

static const sc_plugin plugin = {SHADECHECK_PLUGIN_ABI_VERSION, 1, models};

SHADECHECK_PLUGIN_EXPORT const sc_plugin* shadecheck_plugin(void) { return &plugin; }
