/* The studio's GGX (height-correlated Smith masking, Schlick Fresnel) behind shadecheck's C plugin
 * ABI, parameterised by a perceptual roughness r with alpha = r^2: a correct one, and one whose
 * Schlick term has the exponent 4 instead of 5. Both are reciprocal, bounded BRDFs that pass every
 * property validator; CMake declares them against REFERENCE cook-torrance-ggx-smith-correlated-schlick
 * with MAP "alpha=roughness^2", and only that comparison rejects the wrong one. They leave sampling
 * to shadecheck (cosine-weighted), so they are compared by eval (DIFF_EVAL_ONLY). */
#include <math.h>
#include <stdlib.h>

#include "shadecheck/plugin.h"

typedef struct ggx {
    double alpha;
    double f0[3];
    int schlick_exponent;
} ggx;

static void* create(const double* v, int schlick_exponent) {
    ggx* m = malloc(sizeof *m);
    m->alpha = v[0] * v[0];
    for (int c = 0; c < 3; ++c) m->f0[c] = v[1 + c];
    m->schlick_exponent = schlick_exponent;
    return m;
}
static void* create_correct(const double* v) { return create(v, 5); }
static void* create_schlick4(const double* v) { return create(v, 4); /* the bug */ }
static void destroy(void* m) { free(m); }

/* Smith's Lambda for GGX, (-1 + sqrt(1 + alpha^2 tan^2 theta))/2, written without cancellation. */
static double lambda(double alpha, sc_vec3 w) {
    double a2s2 = alpha * alpha * (w.x * w.x + w.y * w.y);
    return a2s2 / (2.0 * w.z * (sqrt(w.z * w.z + a2s2) + w.z));
}

static sc_rgb eval(const void* p, sc_vec3 wi, sc_vec3 wo) {
    const ggx* m = p;
    sc_rgb f = {0, 0, 0};
    if (wi.z <= 0 || wo.z <= 0) return f;
    sc_vec3 sum = {wi.x + wo.x, wi.y + wo.y, wi.z + wo.z};
    double length = sqrt(sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
    if (length <= 0) return f;
    sc_vec3 h = {sum.x / length, sum.y / length, sum.z / length};
    double a2 = m->alpha * m->alpha;
    double s = h.x * h.x + h.y * h.y + a2 * h.z * h.z;
    double d = a2 / (M_PI * s * s);
    double g = 1.0 / (1.0 + lambda(m->alpha, wi) + lambda(m->alpha, wo));
    double common = d * g / (4.0 * wi.z * wo.z);
    double cos_theta_d = fmin(0.5 * length, 1.0);
    double power = pow(1.0 - cos_theta_d, m->schlick_exponent);
    f.r = common * (m->f0[0] + (1.0 - m->f0[0]) * power);
    f.g = common * (m->f0[1] + (1.0 - m->f0[1]) * power);
    f.b = common * (m->f0[2] + (1.0 - m->f0[2]) * power);
    return f;
}

static const sc_parameter parameters[] = {
    /* From 0.3: a sharper lobe under cosine-weighted sampling needs far more samples to validate. */
    {"roughness", 0, 0.3, 1.0, {0.5, 0, 0}, "perceptual roughness r (alpha = r^2)"},
    {"f0", 1, 0.0, 1.0, {0.9, 0.6, 0.3}, "reflectance at normal incidence"},
};
static const double typical[] = {0.5, 0.9, 0.6, 0.3};
static const sc_preset presets[] = {{"typical", typical, 0}};

static const sc_model models[] = {
    {"studio-ggx", "a studio's GGX by perceptual roughness", "Walter et al. 2007; Heitz 2014; Schlick 1994",
     "f = D G2 F / (4 cos_i cos_o), alpha = roughness^2", {1, 1, 1, 0}, 2, parameters, 1, presets, create_correct,
     destroy, eval, NULL, NULL},
    {"studio-ggx-schlick4", "the same GGX with Schlick's exponent 4", "Walter et al. 2007; Heitz 2014; Schlick 1994",
     "f = D G2 F / (4 cos_i cos_o), F = f0 + (1 - f0)(1 - cos_d)^4 (should be ^5)", {1, 1, 1, 0}, 2, parameters, 1,
     presets, create_schlick4, destroy, eval, NULL, NULL},
};

static const sc_plugin plugin = {SHADECHECK_PLUGIN_ABI_VERSION, 2, models};

SHADECHECK_PLUGIN_EXPORT const sc_plugin* shadecheck_plugin(void) { return &plugin; }
