// shadecheck_bench_scaling: how cost grows with the work, one axis at a time, each with the
// exponent b of cost ∝ size^b fitted by least squares in log-log space (bench/power_law_fit.h).
//
//   shadecheck_bench_scaling [--repetitions N] [--threads T] [--json FILE] [--quick]
//                            [--isa sse2|sse4.2|avx|avx2|avx512|native]
//
// Axes (medians of N repetitions, default 5, on T threads, default 1):
//   pixels     the `povray` integrator's trace of references/19_mesh_100k at 128² … 1024²
//   triangles  the same scene at 512², its cube-sphere mesh at 12·n² triangles, 10^3 … 10^6: the
//              trace (Embree's BVH: expected far below linear) and the BVH build (expected ~linear)
//   lights     the same scene at 512² with 1 … 16 point lights on a ring (a shadow ray each)
//   evaluations Blinn-Phong eval (double) over random directions, 10^4 … 10^7 calls
//   samples    the furnace integrator on references/23_lecture_models, 16 … 256 samples per pixel
// Each cost is the median CPU time of the process (so T > 1 sums the threads).
// --quick uses fewer and smaller sizes (for a smoke run). --isa holds Embree to an instruction
// set (default $SHADECHECK_ISA, else native); the JSON names it and the CPU. Exit 2 on bad usage, 3 on an internal
// error.
#include <tbb/global_control.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/median.h"
#include "bench/power_law_fit.h"
#include "bench/tool_arguments.h"
#include "io/exit_status.h"
#include "models/blinn_phong.h"
#include "models/rng.h"
#include "models/warps.h"
#include "render/furnace_integrator.h"
#include "render/mesh.h"
#include "render/ray_tracer.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace {

using namespace shadecheck;
using namespace shadecheck::render;
using Json = nlohmann::ordered_json;

using bench::applyIsaArgument;
using bench::integerArgument;
using bench::runIsa;
using bench::UsageError;

struct Options {
    int repetitions = 5;
    int threads = 1;
    bool quick = false;
    std::filesystem::path json;
};

double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Median CPU time of the process (all threads) for `work` over the repetitions: on a machine
// shared with other jobs the CPU time is the work done, while the wall time also counts the
// waiting for a core.
double medianTime(int repetitions, const std::function<void()>& work) {
    std::vector<double> times;
    for (int r = 0; r < repetitions; ++r) {
        const double start = processCpuSeconds();
        work();
        times.push_back(processCpuSeconds() - start);
    }
    return bench::median(times);
}

struct Axis {
    std::string name, sizeName, costName, expectation;
    std::vector<double> sizes, costs;
};

Json axisJson(const Axis& a) {
    const bench::PowerLawFit fit = bench::fitPowerLaw(a.sizes, a.costs);
    Json j;
    j["axis"] = a.name;
    j["size"] = a.sizeName;
    j["cost"] = a.costName;
    j["expected"] = a.expectation;
    j["points"] = Json::array();
    for (std::size_t k = 0; k < a.sizes.size(); ++k) j["points"].push_back({{"size", a.sizes[k]}, {"seconds", a.costs[k]}});
    j["fitted_exponent"] = fit.exponent;
    j["exponent_standard_error"] = fit.exponentStandardError;
    j["r_squared"] = fit.rSquared;
    return j;
}

void printAxis(const Axis& a) {
    const bench::PowerLawFit fit = bench::fitPowerLaw(a.sizes, a.costs);
    std::cout << a.name << " (" << a.costName << " vs " << a.sizeName << "; expected " << a.expectation << ")\n";
    for (std::size_t k = 0; k < a.sizes.size(); ++k)
        std::cout << "  " << std::setw(12) << std::setprecision(6) << a.sizes[k] << std::setw(14) << std::scientific
                  << std::setprecision(3) << a.costs[k] << " s CPU" << std::defaultfloat << "\n";
    std::cout << "  fitted exponent " << std::fixed << std::setprecision(3) << fit.exponent << " ± "
              << fit.exponentStandardError << " (R² " << fit.rSquared << ")\n"
              << std::defaultfloat;
}

std::filesystem::path reference(const std::string& name) {
    return std::filesystem::path(SHADECHECK_REFERENCES_DIR) / name / "scene.json";
}

// The scene's generated mesh (the first object built by the cube-sphere generator).
Object& generatedMesh(Scene& scene) {
    for (Object& o : scene.objects)
        if (o.mesh && o.mesh->generator) return o;
    throw std::runtime_error(scene.file.string() + ": no generated mesh");
}

Axis pixelsAxis(const Options& o, const Scene& scene) {
    Axis a{"pixels", "pixels", "trace (BVH built beforehand)", "1 (linear)", {}, {}};
    const RayTracer tracer(scene);
    const std::vector<int> sides = o.quick ? std::vector<int>{64, 128, 256} : std::vector<int>{128, 256, 512, 1024};
    for (int side : sides) {
        a.sizes.push_back(double(side) * side);
        a.costs.push_back(medianTime(o.repetitions, [&] { renderScene(scene, tracer, {.width = side, .height = side}); }));
    }
    return a;
}

std::vector<Axis> triangleAxes(const Options& o, const Scene& base) {
    const int side = o.quick ? 128 : 512;
    const std::string at = " at " + std::to_string(side) + "² (BVH built beforehand)";
    Axis trace{"triangles", "mesh triangles", "trace" + at, "far below 1 (log-like)", {}, {}};
    Axis build{"bvh-build", "mesh triangles", "Embree BVH build", "about 1 (n log n)", {}, {}};
    // 12·n² triangles: n = 9, 29, 92, 289 give 972, 10,092, 101,568 and 1,002,252.
    const std::vector<int> subdivisions = o.quick ? std::vector<int>{9, 29} : std::vector<int>{9, 29, 92, 289};
    for (int n : subdivisions) {
        Scene scene = base;
        Object& mesh = generatedMesh(scene);
        CubeSphereGenerator g = *mesh.mesh->generator;
        g.subdivisions = n;
        mesh.mesh = std::make_shared<const Mesh>(generateCubeSphere(g, mesh.mesh->smooth));
        const double triangles = double(mesh.mesh->triangleCount());
        build.sizes.push_back(triangles);
        build.costs.push_back(medianTime(o.repetitions, [&] { const RayTracer t(scene); }));
        const RayTracer tracer(scene);
        trace.sizes.push_back(triangles);
        trace.costs.push_back(medianTime(o.repetitions, [&] { renderScene(scene, tracer, {.width = side, .height = side}); }));
    }
    return {trace, build};
}

Axis lightsAxis(const Options& o, const Scene& base) {
    const int side = o.quick ? 128 : 512;
    Axis a{"lights", "point lights", "trace at " + std::to_string(side) + "² (BVH built beforehand)",
           "below 1, tending to 1 (fixed primary rays, plus a shadow ray and shading per light)", {}, {}};
    const std::vector<int> counts = o.quick ? std::vector<int>{1, 2, 4} : std::vector<int>{1, 2, 4, 8, 16};
    for (int count : counts) {
        Scene scene = base;
        scene.lights.clear();
        // On a ring above the scene, each 1/count as bright (the image stays in range).
        for (int k = 0; k < count; ++k) {
            const double angle = 2.0 * 3.141592653589793 * k / count;
            Light l;
            l.position = {5.0 * std::cos(angle), 6.0, -4.0 + 5.0 * std::sin(angle)};
            l.color = Rgbd(1.0 / count);
            scene.lights.push_back(l);
        }
        const RayTracer tracer(scene);
        a.sizes.push_back(count);
        a.costs.push_back(medianTime(o.repetitions, [&] { renderScene(scene, tracer, {.width = side, .height = side}); }));
    }
    return a;
}

Axis evaluationsAxis(const Options& o) {
    Axis a{"evaluations", "BRDF evaluations", "Blinn-Phong eval, double, scalar", "1 (linear)", {}, {}};
    // 64 Ki random direction pairs (3 MiB, in L2/L3), cycled: the cost per call stays the same.
    constexpr std::size_t kInputs = 1 << 16;
    std::vector<Vec3<double>> wi(kInputs), wo(kInputs);
    for (std::size_t i = 0; i < kInputs; ++i) {
        CounterRng rng(0x5ca1e, i);
        wi[i] = sampleUniformHemisphere(rng.uniform2<double>());
        wo[i] = sampleUniformHemisphere(rng.uniform2<double>());
    }
    const BlinnPhong<double> model;
    const std::vector<double> counts = o.quick ? std::vector<double>{1e4, 1e5} : std::vector<double>{1e4, 1e5, 1e6, 1e7};
    for (double count : counts) {
        volatile double sink = 0.0;  // the result leaves through memory, so the loop is not removed
        a.sizes.push_back(count);
        a.costs.push_back(medianTime(o.repetitions, [&] {
            double sum = 0.0;
            const auto n = static_cast<std::size_t>(count);
            for (std::size_t i = 0; i < n; ++i) sum += model.eval(wi[i % kInputs], wo[i % kInputs]).g;
            sink = sink + sum;
        }));
    }
    return a;
}

Axis samplesAxis(const Options& o) {
    Axis a{"samples", "Monte Carlo samples per pixel", "furnace integrator, references/23_lecture_models",
           "1 (linear)", {}, {}};
    const Scene scene = loadScene(reference("23_lecture_models"));
    const std::vector<int> counts = o.quick ? std::vector<int>{1, 2, 4} : std::vector<int>{16, 32, 64, 128, 256};
    for (int spp : counts) {
        a.sizes.push_back(spp);
        a.costs.push_back(medianTime(o.repetitions, [&] { renderFurnace(scene, {.samplesPerPixel = spp}); }));
    }
    return a;
}

Options parseArguments(const std::vector<std::string>& args) {
    Options o;
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& a = args[k];
        const bool hasValue = k + 1 < args.size();
        if (a == "--repetitions" && hasValue) o.repetitions = integerArgument(a, args[++k], 1, 1000);
        else if (a == "--threads" && hasValue) o.threads = integerArgument(a, args[++k], 1, 256);
        else if (a == "--json" && hasValue) o.json = args[++k];
        else if (a == "--quick") o.quick = true;
        else if (a == "--isa" && hasValue) applyIsaArgument(args[++k]);
        else throw UsageError(a + ": unknown option or missing value");
    }
    return o;
}

int run(const Options& o) {
    const std::string isa = runIsa();  // a bad SHADECHECK_ISA is a usage error before any work
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(o.threads));
    const Scene mesh = loadScene(reference("19_mesh_100k"));
    std::vector<Axis> axes;
    axes.push_back(pixelsAxis(o, mesh));
    for (Axis& a : triangleAxes(o, mesh)) axes.push_back(std::move(a));
    axes.push_back(lightsAxis(o, mesh));
    axes.push_back(evaluationsAxis(o));
    axes.push_back(samplesAxis(o));
    Json out;
    out["tool"] = "shadecheck_bench_scaling";
    out["cpu_model"] = cpuModel();
    out["isa"] = isa;
    out["threads"] = o.threads;
    out["repetitions"] = o.repetitions;
    out["statistic"] = "median process CPU time over repetitions; exponent b of cost = a size^b, least squares on logs";
    out["axes"] = Json::array();
    for (const Axis& a : axes) {
        printAxis(a);
        out["axes"].push_back(axisJson(a));
    }
    if (!o.json.empty()) {
        std::ofstream f(o.json);
        f << out.dump(2) << "\n";
        if (!f) throw std::runtime_error(o.json.string() + ": cannot write the JSON");
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(parseArguments(std::vector<std::string>(argv + 1, argv + argc)));
    } catch (...) {
        return reportFailure("shadecheck_bench_scaling", std::cerr);
    }
}
