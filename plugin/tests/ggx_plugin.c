/* A GGX microfacet plugin (height-correlated Smith masking, Schlick Fresnel) parameterised by a
 * perceptual roughness r, built once per GGX_PLUGIN_KIND_* for the differential check's tests:
 * "right" uses alpha = r^2 (what --map 'alpha=roughness^2' states), "unsquared" uses alpha = r,
 * and "schlick4" has Schlick's exponent 4 instead of 5. All three are reciprocal, bounded and
 * valid BRDFs; only a comparison with the reference model tells the wrong ones apart.
 * "float32" is "right" computed in single precision, as most shading code is, and declares it;
 * "float32_asymmetric" is that with a 2% asymmetry planted (f scaled by 1 + 0.02 cos_i), the
 * smallest real fault the reciprocity validator exists for. */
#include <stdlib.h>
#include <tgmath.h> /* sqrt of a float is a float */

#include "shadecheck/plugin.h"

#if defined(GGX_PLUGIN_KIND_float32) || defined(GGX_PLUGIN_KIND_float32_asymmetric)
typedef float real;
#define GGX_PLUGIN_PRECISION SC_PRECISION_FLOAT32
#else
typedef double real;
#define GGX_PLUGIN_PRECISION SC_PRECISION_FLOAT64
#endif

typedef struct instance {
    real alpha;
    real f0[3];
} instance;

static void* create(const double* values) {
    instance* m = (instance*)malloc(sizeof(instance));
#if defined(GGX_PLUGIN_KIND_unsquared)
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

/* Smith's Lambda for GGX, (-1 + sqrt(1 + alpha^2 tan^2))/2, without the cancellation near the normal. */
typedef struct vec { real x, y, z; } vec;

static real lambda(real alpha, vec w) {
    real a2s2 = alpha * alpha * (w.x * w.x + w.y * w.y);
    real root = sqrt(w.z * w.z + a2s2);
    return a2s2 / ((real)2 * w.z * (root + w.z));
}

static sc_rgb eval(const void* p, sc_vec3 inWi, sc_vec3 inWo) {
    const instance* m = (const instance*)p;
    sc_rgb zero = {0, 0, 0};
    const vec wi = {(real)inWi.x, (real)inWi.y, (real)inWi.z}, wo = {(real)inWo.x, (real)inWo.y, (real)inWo.z};
    if (wi.z <= 0 || wo.z <= 0) return zero;
    vec sum = {wi.x + wo.x, wi.y + wo.y, wi.z + wo.z};
    real length = sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
    if (length <= 0) return zero;
    vec h = {sum.x / length, sum.y / length, sum.z / length};
    real cosThetaD = (real)0.5 * length;
    real a2 = m->alpha * m->alpha;
    real s = h.x * h.x + h.y * h.y + a2 * h.z * h.z;
    real d = a2 / ((real)M_PI * s * s);
    real g = (real)1 / ((real)1 + lambda(m->alpha, wi) + lambda(m->alpha, wo));
    real common = d * g / ((real)4 * wi.z * wo.z);
#if defined(GGX_PLUGIN_KIND_float32_asymmetric)
    common *= (real)1 + (real)0.02 * wi.z;
#endif
    real c = (real)1 - (cosThetaD > (real)1 ? (real)1 : cosThetaD);
#if defined(GGX_PLUGIN_KIND_schlick4)
    real power = c * c * c * c;
#else
    real power = c * c * c * c * c;
#endif
    sc_rgb f = {common * (m->f0[0] + ((real)1 - m->f0[0]) * power), common * (m->f0[1] + ((real)1 - m->f0[1]) * power),
                common * (m->f0[2] + ((real)1 - m->f0[2]) * power)};
    return f;
}

static const sc_parameter parameters[] = {
    {"roughness", 0, 0.01, 1.0, {0.5, 0, 0}, "perceptual roughness r (alpha = r^2)"},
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
