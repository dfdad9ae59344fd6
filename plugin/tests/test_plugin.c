/* A Lambertian test plugin, built once per TEST_PLUGIN_KIND_* to show each way user code can
 * fail: it crashes, aborts, hangs, overflows its stack, returns NaN or garbage, lacks the entry
 * symbol, or declares the wrong ABI version; or misbehaves without being wrong: it exits with
 * status 0 in the middle of a call, prints to stdout, forks a process that would outlive it, or
 * hangs in create(), or allocates a gibibyte there;
 * or describes itself ambiguously: duplicate model or preset names, a name with a control character,
 * a model_count of 0, -1 or 10^6.
 * The "good" kind is a correct Lambertian BRDF. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "shadecheck/plugin.h"

typedef struct instance { double kd[3]; } instance;

static void* create(const double* values) {
#if defined(TEST_PLUGIN_KIND_allocates)
    /* A gibibyte, touched: granted without a memory limit; refused under a smaller one, which
     * this plugin reports by aborting. */
    {
        const size_t bytes = (size_t)1 << 30;
        char* block = (char*)malloc(bytes);
        if (!block) abort();
        for (size_t k = 0; k < bytes; k += 4096) block[k] = 1;
        free(block);
    }
#elif defined(TEST_PLUGIN_KIND_hang_in_create)
    /* One line per call, where the test reads how often create() was entered. */
    const char* calls = getenv("TEST_PLUGIN_CREATE_LOG");
    if (calls) {
        FILE* f = fopen(calls, "a");
        if (f) {
            fputs("create\n", f);
            fclose(f);
        }
    }
    for (volatile int forever = 1; forever;) {
    }
#elif defined(TEST_PLUGIN_KIND_printf)
    printf("create(%g, %g, %g)\n", values[0], values[1], values[2]);
#elif defined(TEST_PLUGIN_KIND_forks)
    /* A helper process that would sleep for five minutes, its PID written where the test reads it. */
    pid_t helper = fork();
    if (helper == 0) {
        sleep(300);
        _exit(0);
    }
    const char* pidFile = getenv("TEST_PLUGIN_PID_FILE");
    if (pidFile && helper > 0) {
        FILE* f = fopen(pidFile, "a");
        if (f) {
            fprintf(f, "%d\n", (int)helper);
            fclose(f);
        }
    }
#endif
    instance* m = (instance*)malloc(sizeof(instance));
    m->kd[0] = values[0];
    m->kd[1] = values[1];
    m->kd[2] = values[2];
    return m;
}

static void destroy(void* m) { free(m); }

#if defined(TEST_PLUGIN_KIND_stack_overflow)
static double recurse(volatile double depth) { return recurse(depth + 1.0) + 1.0; }
#endif

static sc_rgb eval(const void* p, sc_vec3 wi, sc_vec3 wo) {
    const instance* m = (const instance*)p;
    sc_rgb zero = {0, 0, 0};
    if (wi.z <= 0 || wo.z <= 0) return zero;
#if defined(TEST_PLUGIN_KIND_segfault)
    if (wi.z < 0.5) {
        volatile int* nowhere = 0;
        *nowhere = 1;
    }
#elif defined(TEST_PLUGIN_KIND_abort)
    if (wi.z < 0.5) abort();
#elif defined(TEST_PLUGIN_KIND_hang)
    if (wi.z < 0.5)
        for (volatile int forever = 1; forever;) {
        }
#elif defined(TEST_PLUGIN_KIND_stack_overflow)
    if (wi.z < 0.5) return (sc_rgb){recurse(0), 0, 0};
#elif defined(TEST_PLUGIN_KIND_exit0)
    if (wi.z < 0.5) exit(0);
#elif defined(TEST_PLUGIN_KIND_printf)
    if (wi.z < 0.5) printf("eval: wi.z = %g\n", wi.z);
#elif defined(TEST_PLUGIN_KIND_nan)
    return (sc_rgb){NAN, NAN, NAN};
#elif defined(TEST_PLUGIN_KIND_garbage)
    return (sc_rgb){(double)rand() - RAND_MAX / 2, 1e300 * wi.x, -1.0};
#endif
    sc_rgb f = {m->kd[0] / M_PI, m->kd[1] / M_PI, m->kd[2] / M_PI};
    return f;
}

static const sc_parameter parameters[] = {
    {"kd", 1, 0.0, 1.0, {0.8, 0.8, 0.8}, "diffuse reflectance"},
};
static const double typicalValues[] = {0.8, 0.5, 0.3};
static const double whiteValues[] = {1.0, 1.0, 1.0};
static const sc_preset presets[] = {
    {"typical", typicalValues, 0},
#if defined(TEST_PLUGIN_KIND_duplicate_preset)
    {"typical", whiteValues, 1},
#elif defined(TEST_PLUGIN_KIND_control_name)
    {"white\nPASS  forged line", whiteValues, 1},
#else
    {"white", whiteValues, 1},
#endif
};

#if defined(TEST_PLUGIN_KIND_duplicate_model)
/* Two models of one name: the second must not go unjudged behind the first. */
static const sc_model models[] = {
    {"test-lambert", "Lambertian test plugin", "Lambert 1760", "f = kd / pi", {1, 1, 1, 0}, 1, parameters, 2, presets,
     create, destroy, eval, NULL, NULL},
    {"test-lambert", "the same name again", "Lambert 1760", "f = kd", {1, 1, 1, 0}, 1, parameters, 2, presets, create,
     destroy, eval, NULL, NULL},
};
#define TEST_MODEL_COUNT 2
#elif defined(TEST_PLUGIN_KIND_bad_precision)
/* Version 2's precision field holding none of the SC_PRECISION_* values. */
static const sc_model models[] = {{"test-lambert", "Lambertian test plugin", "Lambert 1760", "f = kd / pi", {1, 1, 1, 0}, 1,
                                   parameters, 2, presets, create, destroy, eval, NULL, NULL, 7}};
#elif defined(TEST_PLUGIN_KIND_batch) || defined(TEST_PLUGIN_KIND_batch_segfault)
/* Version 3's batch entry points, each batch call counted for the test
 * (test_plugin_batch_calls); the segfault kind crashes inside eval_batch. */
static int batchCalls = 0;
SHADECHECK_PLUGIN_EXPORT int test_plugin_batch_calls(void) { return batchCalls; }
static double pdf(const void* p, sc_vec3 wi, sc_vec3 wo) {
    (void)p;
    return wi.z > 0 && wo.z > 0 ? wi.z / M_PI : 0.0;
}
static void evalBatch(const void* p, int count, const sc_vec3* wi, const sc_vec3* wo, sc_rgb* out) {
    ++batchCalls;
    for (int k = 0; k < count; ++k) {
#if defined(TEST_PLUGIN_KIND_batch_segfault)
        if (wi[k].z > 0 && wi[k].z < 0.5) {
            volatile int* nowhere = 0;
            *nowhere = 1;
        }
#endif
        out[k] = eval(p, wi[k], wo[k]);
    }
}
static void pdfBatch(const void* p, int count, const sc_vec3* wi, const sc_vec3* wo, double* out) {
    ++batchCalls;
    for (int k = 0; k < count; ++k) out[k] = pdf(p, wi[k], wo[k]);
}
static const sc_model models[] = {{"test-lambert", "Lambertian test plugin with batch entry points", "Lambert 1760",
                                   "f = kd / pi", {1, 1, 1, 0}, 1, parameters, 2, presets, create, destroy, eval, pdf,
                                   NULL, SC_PRECISION_FLOAT64, evalBatch, pdfBatch}};
#else
static const sc_model models[] = {{
    "test-lambert",
    "Lambertian test plugin",
    "Lambert 1760",
    "f = kd / pi",
    {1, 1, 1, 0},
    1,
    parameters,
    2,
    presets,
    create,
    destroy,
    eval,
    NULL,
    NULL,
}};
#endif

#if defined(TEST_PLUGIN_KIND_count_zero)
#define TEST_MODEL_COUNT 0
#elif defined(TEST_PLUGIN_KIND_count_negative)
#define TEST_MODEL_COUNT -1
#elif defined(TEST_PLUGIN_KIND_count_huge)
#define TEST_MODEL_COUNT 1000000
#elif !defined(TEST_MODEL_COUNT)
#define TEST_MODEL_COUNT 1
#endif

#if defined(TEST_PLUGIN_KIND_wrong_abi)
static const sc_plugin plugin = {99, 1, models};
#else
static const sc_plugin plugin = {SHADECHECK_PLUGIN_ABI_VERSION, TEST_MODEL_COUNT, models};
#endif

#if !defined(TEST_PLUGIN_KIND_no_symbol)
SHADECHECK_PLUGIN_EXPORT const sc_plugin* shadecheck_plugin(void) { return &plugin; }
#else
SHADECHECK_PLUGIN_EXPORT const sc_plugin* some_other_name(void) { return &plugin; }
#endif
