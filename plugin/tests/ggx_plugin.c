/* A GGX microfacet plugin (height-correlated Smith masking, Schlick Fresnel) parameterised by a
 * perceptual roughness r, built once per GGX_PLUGIN_KIND_* for the differential check's tests:
 * "right" uses alpha = r^2 (what --map 'alpha=roughness^2' states), "unsquared" uses alpha = r,
 * and "schlick4" has Schlick's exponent 4 instead of 5. All three are reciprocal, bounded and
 * valid BRDFs; only a comparison with the reference model tells the wrong ones apart. */
#include <math.h>
#include <stdlib.h>

#include "shadecheck/plugin.h"

typedef struct instance {
    double alpha;
    double f0[3];
} instance;

static void* create(const double* values) {
    instance* m = (instance*)malloc(sizeof(instance));
#if defined(GGX_PLUGIN_KIND_unsquared)
    m->alpha = values[0];
#else
    m->alpha = values[0] * values[0];
#endif
    m->f0[0] = values[1];
    m->f0[1] = values[2];
    m->f0[2] = values[3];
    return m;
}

static void destroy(void* m) { free(m); }

/* Smith's Lambda for GGX, (-1 + sqrt(1 + alpha^2 tan^2))/2, without the cancellation near the normal. */
static double lambda(double alpha, sc_vec3 w) {
    double a2s2 = alpha * alpha * (w.x * w.x + w.y * w.y);
    double root = sqrt(w.z * w.z + a2s2);
    return a2s2 / (2.0 * w.z * (root + w.z));
}

static sc_rgb eval(const void* p, sc_vec3 wi, sc_vec3 wo) {
    const instance* m = (const instance*)p;
    sc_rgb zero = {0, 0, 0};
    if (wi.z <= 0 || wo.z <= 0) return zero;
    sc_vec3 sum = {wi.x + wo.x, wi.y + wo.y, wi.z + wo.z};
    double length = sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
    if (length <= 0) return zero;
    sc_vec3 h = {sum.x / length, sum.y / length, sum.z / length};
    double cosThetaD = 0.5 * length;
    double a2 = m->alpha * m->alpha;
    double s = h.x * h.x + h.y * h.y + a2 * h.z * h.z;
    double d = a2 / (M_PI * s * s);
    double g = 1.0 / (1.0 + lambda(m->alpha, wi) + lambda(m->alpha, wo));
    double common = d * g / (4.0 * wi.z * wo.z);
    double c = 1.0 - (cosThetaD > 1.0 ? 1.0 : cosThetaD);
#if defined(GGX_PLUGIN_KIND_schlick4)
    double power = c * c * c * c;
#else
    double power = c * c * c * c * c;
#endif
    sc_rgb f = {common * (m->f0[0] + (1.0 - m->f0[0]) * power), common * (m->f0[1] + (1.0 - m->f0[1]) * power),
                common * (m->f0[2] + (1.0 - m->f0[2]) * power)};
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
}};

static const sc_plugin plugin = {SHADECHECK_PLUGIN_ABI_VERSION, 1, models};

SHADECHECK_PLUGIN_EXPORT const sc_plugin* shadecheck_plugin(void) { return &plugin; }
