/* shadecheck plugin ABI: how a shared library hands its reflection models to shadecheck.
 *
 * A plugin exports one C function, shadecheck_plugin_models, returning an array of model
 * descriptions. shadecheck loads the library in a child process, so a crash, an abort, a hang
 * or a stack overflow in the plugin becomes that model's failed verdict instead of ending the
 * run. Conventions are shadecheck's (models/frame.h): local frame with the normal at +z, wi
 * toward the light, wo toward the viewer, both unit and pointing away from the surface; eval
 * returns f in 1/sr without the cosine.
 *
 * Version 2: each model declares the precision it computes in (`precision`). A library built
 * against version 1 still loads, its models judged as float64. Another version is refused with a
 * message naming both.
 */
#ifndef SHADECHECK_PLUGIN_H
#define SHADECHECK_PLUGIN_H

#ifdef __cplusplus
extern "C" {
#endif

#define SHADECHECK_PLUGIN_ABI_VERSION 2

#if defined(__GNUC__)
#define SHADECHECK_PLUGIN_EXPORT __attribute__((visibility("default")))
#else
#define SHADECHECK_PLUGIN_EXPORT
#endif

/* The floating-point format a model's eval, pdf and sample compute in, whatever the double
 * arguments and results of this interface: shadecheck scales each validator's tolerance with its
 * unit roundoff (2^-53, 2^-24, 2^-11). */
enum {
    SC_PRECISION_FLOAT64 = 0, /* also what a zeroed description declares */
    SC_PRECISION_FLOAT32 = 1,
    SC_PRECISION_FLOAT16 = 2
};

typedef struct sc_vec3 { double x, y, z; } sc_vec3;
typedef struct sc_rgb { double r, g, b; } sc_rgb;

/* One declared parameter; a colour takes three consecutive values (r, g, b). Ranges are closed. */
typedef struct sc_parameter {
    const char* name;
    int is_color;
    double min, max;
    double default_value[3]; /* a scalar uses default_value[0] */
    const char* description;
} sc_parameter;

/* The properties the model claims (1 = claimed). */
typedef struct sc_claims {
    int reciprocal;
    int energy_conserving;
    int isotropic;
    int has_delta_lobe;
} sc_claims;

/* A named parameter setting: `values` holds one slot per scalar and three per colour, in the
 * order of the parameters. */
typedef struct sc_preset {
    const char* name;
    const double* values;
    int lossless; /* claims to lose no energy at any angle */
} sc_preset;

typedef struct sc_sample {
    sc_vec3 wi;
    sc_rgb f;
    double pdf;     /* solid angle; 1 for a delta lobe */
    sc_rgb weight;  /* f·cosθi/pdf (for a delta lobe: the reflectance) */
    int is_delta;
} sc_sample;

typedef struct sc_model {
    const char* name;     /* lower-case, dashes: "my-ggx" */
    const char* summary;  /* one line */
    const char* citation; /* paper and equation */
    const char* formula;  /* f(wi, wo) in plain text */
    sc_claims claims;
    int parameter_count;
    const sc_parameter* parameters;
    int preset_count; /* the first preset is the typical one */
    const sc_preset* presets;

    /* Builds an instance from parameter values (validated against the declared ranges first). */
    void* (*create)(const double* values);
    void (*destroy)(void* instance);
    /* Required. */
    sc_rgb (*eval)(const void* instance, sc_vec3 wi, sc_vec3 wo);
    /* Optional (NULL): without them shadecheck samples the cosine-weighted hemisphere itself.
     * sample returns 0 when it produces no direction. */
    double (*pdf)(const void* instance, sc_vec3 wi, sc_vec3 wo);
    int (*sample)(const void* instance, sc_vec3 wo, double u1, double u2, double u_lobe, sc_sample* out);

    /* Version 2: SC_PRECISION_FLOAT64, SC_PRECISION_FLOAT32 or SC_PRECISION_FLOAT16. */
    int precision;
} sc_model;

typedef struct sc_plugin {
    int abi_version; /* SHADECHECK_PLUGIN_ABI_VERSION */
    int model_count;
    const sc_model* models;
} sc_plugin;

/* The one symbol a plugin exports. */
SHADECHECK_PLUGIN_EXPORT const sc_plugin* shadecheck_plugin(void);

#ifdef __cplusplus
}
#endif

#endif /* SHADECHECK_PLUGIN_H */
