// shadecheck_bench_render: our `povray` integrator against POV-Ray 3.7 on the same reference scenes,
// at the same resolution and thread count, in interleaved repetitions; medians and ratios as JSON.
// Every run also compares our image with POV-Ray's (the scene's thresholds), so speed is never
// bought with a wrong image.
//
//   shadecheck_bench_render [scene-dir|scene.json ...] [--size W H] [--threads 1,2]
//                           [--repetitions N] [--json FILE] [--work-dir DIR] [--ours-only]
//                           [--isa sse2|sse4.2|avx|avx2|avx512|native] [--bvh]
//
// Defaults: references/19_mesh_100k, 1024×1024, threads 1 and 2, 5 repetitions. Each scene also
// gets the rate of tracing alone (bench/tool/trace_limit.h) and the share of it the render reaches. --ours-only skips
// POV-Ray (no ratios, no image check): our times alone, e.g. under a profiler. --isa holds Embree
// to an instruction set (default $SHADECHECK_ISA, else native); the JSON names it and the CPU.
// --bvh puts every scene in Embree's BVH, a small analytic one too (which by default is traced as
// a shape list, render/shape_list.h): the two side by side; the JSON says which each scene used.
// Times (seconds, medians over the repetitions):
//   POV-Ray: trace and parse, wall and CPU, as POV-Ray reports them (+GA statistics); whole
//            process: wall time of the povray command (parse, bounding, trace, writing the EXR).
//   ours:    load (JSON parse and mesh generation), BVH build (Embree commit), set-up (the render's
//            threads woken and pinned, bench/tool/ready_threads.h), trace (set-up done to image
//            done, wall and CPU of the process); whole process: wall time of this tool run as a
//            child that loads, builds, renders and writes the EXR.
// The trace ratio compares trace with trace (our BVH build and set-up are reported apart, and
// beside it the ratio with both counted); the whole-process ratio compares the two commands.
// Exit codes: 0 every image within its thresholds, 1 an image is not, 2 usage or bad input,
// 3 internal error (POV-Ray failed, no statistics in its output).
#include <tbb/global_control.h>
#include <unistd.h>


#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/median.h"
#include "bench/povray_statistics.h"
#include "bench/tool/ready_threads.h"
#include "bench/tool/trace_limit.h"
#include "bench/tool_arguments.h"
#include "io/child_process.h"
#include "io/command_line.h"
#include "io/exit_status.h"
#include "render/image_compare.h"
#include "render/image_io.h"
#include "render/povray_export.h"
#include "render/ray_tracer.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace {

using namespace shadecheck;
using namespace shadecheck::render;
using Json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

using bench::applyIsaArgument;
using bench::integerArgument;
using bench::runIsa;
using bench::UsageError;

class InternalError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct Options {
    std::vector<std::filesystem::path> scenes;
    int width = 1024, height = 1024;
    std::vector<int> threads{1, 2};
    int repetitions = 5;
    std::filesystem::path json;
    std::filesystem::path workDir;
    bool oursOnly = false;
    Acceleration acceleration = Acceleration::Automatic;
};

Options parseArguments(const std::vector<std::string>& args) {
    Options o;
    for (std::size_t k = 0; k < args.size(); ++k) {
        const std::string& a = args[k];
        const std::size_t left = args.size() - k - 1;
        if (a == "--size" && left >= 2) {
            o.width = integerArgument("--size (width)", args[++k], 1, kMaxImageSide);
            o.height = integerArgument("--size (height)", args[++k], 1, kMaxImageSide);
        } else if (a == "--threads" && left >= 1) {
            o.threads.clear();
            std::stringstream list(args[++k]);
            for (std::string item; std::getline(list, item, ',');) o.threads.push_back(integerArgument("--threads", item, 1, 256));
            if (o.threads.empty()) throw UsageError("--threads: expected a list such as 1,2");
        } else if (a == "--repetitions" && left >= 1) {
            o.repetitions = integerArgument("--repetitions", args[++k], 1, 1000);
        } else if (a == "--json" && left >= 1) {
            o.json = args[++k];
        } else if (a == "--work-dir" && left >= 1) {
            o.workDir = args[++k];
        } else if (a == "--isa" && left >= 1) {
            applyIsaArgument(args[++k]);
        } else if (a == "--bvh") {
            o.acceleration = Acceleration::Bvh;
        } else if (a == "--ours-only") {
            o.oursOnly = true;
        } else if (a.starts_with("--")) {
            throw UsageError(a + ": unknown option or missing value");
        } else {
            std::filesystem::path p = a;
            if (std::filesystem::is_directory(p)) p /= "scene.json";
            if (!std::filesystem::is_regular_file(p)) throw UsageError(a + ": no such scene file or folder");
            o.scenes.push_back(p);
        }
    }
    if (o.scenes.empty()) o.scenes.push_back(std::filesystem::path(SHADECHECK_REFERENCES_DIR) / "19_mesh_100k" / "scene.json");
    return o;
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Runs a command with both its outputs to `log`; returns its wall time. Throws InternalError naming
// the command and the log when it fails.
double runTimed(const std::vector<std::string>& argv, const std::filesystem::path& log) {
    const auto start = Clock::now();
    const ChildExit child = runChild({.argv = argv, .output = ChildProcess::Output::File, .outputFile = log});
    const double wall = seconds(Clock::now() - start);
    if (child.kind != ChildExit::Kind::Exited || child.exitCode != 0) {
        throw InternalError("command " + child.describe() + ": " + shellCommand(argv) + " (see " + log.string() + ")");
    }
    return wall;
}

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct PovrayRun {
    double traceWall = 0.0, traceCpu = 0.0, parseWall = 0.0, processWall = 0.0;
};

PovrayRun runPovray(const Scene& scene, const std::filesystem::path& pov, const std::filesystem::path& exr,
                    int threads, const std::filesystem::path& log) {
    // The references' command line (-A -D +Q9 +FE, half EXR), with POV-Ray's thread count set and its
    // statistics stream switched back on (+GA after the command's -GA); the image is unaffected.
    std::vector<std::string> command = povrayArguments(scene, pov, exr);
    command.insert(command.end(), {"+GA", "+WT" + std::to_string(threads)});
    PovrayRun run;
    run.processWall = runTimed(command, log);
    const bench::PovrayStatistics stats = bench::parsePovrayStatistics(readText(log));
    if (!stats.trace || !stats.parse)
        throw InternalError("no 'Trace Time' and 'Parse Time' statistics in POV-Ray's output " + log.string() +
                            " (command: " + shellCommand(command) + ")");
    if (stats.trace->threads != threads)
        throw InternalError(log.string() + ": POV-Ray traced with " + std::to_string(stats.trace->threads) +
                            " thread(s), asked for " + std::to_string(threads));
    run.traceWall = stats.trace->wallSeconds;
    run.traceCpu = stats.trace->cpuSeconds;
    run.parseWall = stats.parse->wallSeconds;
    return run;
}

struct OurRun {
    double load = 0.0, build = 0.0, setupWall = 0.0, traceWall = 0.0, traceCpu = 0.0, processWall = 0.0;
    bool pinned = false;  // every render thread was on a CPU of its own
    Image image;
};

OurRun runOurs(const std::filesystem::path& sceneFile, int width, int height, int threads, Acceleration acceleration) {
    OurRun run;
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    const auto start = Clock::now();
    const Scene scene = loadScene(sceneFile);
    const auto loaded = Clock::now();
    const RayTracer tracer(scene, selectedIsa(), acceleration);
    const auto built = Clock::now();
    // The threads made ready (ready_threads.h), timed apart as the BVH build is.
    const bench::ReadyThreads ready(threads);
    run.pinned = ready.pinned();
    const auto prepared = Clock::now();
    const double cpuBefore = processCpuSeconds();
    run.image = renderScene(scene, tracer, {.width = width, .height = height});
    run.traceCpu = processCpuSeconds() - cpuBefore;
    const auto traced = Clock::now();
    run.load = seconds(loaded - start);
    run.build = seconds(built - loaded);
    run.setupWall = seconds(prepared - built);
    run.traceWall = seconds(traced - prepared);
    return run;
}

// The child process whose wall time is our whole-process time: load, build, render, write the EXR.
int childRender(const std::vector<std::string>& args) {
    if (args.size() != 6 && !(args.size() == 7 && args[6] == "--bvh"))
        throw UsageError("--child-render <scene.json> <width> <height> <threads> <out.exr> [--bvh]");
    const int threads = integerArgument("--child-render threads", args[4], 1, 256);
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    const Scene scene = loadScene(args[1]);
    const RayTracer tracer(scene, selectedIsa(), args.size() == 7 ? Acceleration::Bvh : Acceleration::Automatic);
    const Image image = renderScene(scene, tracer,
                                    {.width = integerArgument("--child-render width", args[2], 1, kMaxImageSide),
                                     .height = integerArgument("--child-render height", args[3], 1, kMaxImageSide)});
    writeExr(image, args[5], ExrPrecision::Half);
    return 0;
}

std::size_t triangleCount(const Scene& scene) {
    std::size_t n = 0;
    for (const Object& o : scene.objects)
        if (o.mesh) n += o.mesh->triangleCount();
    return n;
}

Json medians(const std::vector<double>& v) {
    Json j;
    j["median"] = bench::median(v);
    j["min"] = *std::min_element(v.begin(), v.end());
    j["samples"] = v;
    return j;
}

// Median times over the repetitions of one (scene, thread count), with the ratios and the image check.
Json benchmarkThreads(const Options& o, const std::filesystem::path& sceneFile, const Scene& scene, int threads,
                      const std::filesystem::path& dir, bool& allPass) {
    const std::filesystem::path pov = dir / "scene.pov";
    const std::filesystem::path povrayExr = dir / ("povray-wt" + std::to_string(threads) + ".exr");
    const std::filesystem::path oursExr = dir / ("ours-wt" + std::to_string(threads) + ".exr");
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::vector<double> povTrace, povTraceCpu, povParse, povProcess;
    std::vector<double> load, build, setup, trace, traceCpu, process;
    int pinnedRuns = 0;
    Image ours;
    for (int rep = 0; rep < o.repetitions; ++rep) {
        // Interleaved, so a change in the machine's load hits both renderers alike.
        if (!o.oursOnly) {
            const PovrayRun p = runPovray(scene, pov, povrayExr, threads, dir / "povray.log");
            povTrace.push_back(p.traceWall);
            povTraceCpu.push_back(p.traceCpu);
            povParse.push_back(p.parseWall);
            povProcess.push_back(p.processWall);
        }
        OurRun r = runOurs(sceneFile, o.width, o.height, threads, o.acceleration);
        load.push_back(r.load);
        build.push_back(r.build);
        setup.push_back(r.setupWall);
        pinnedRuns += r.pinned ? 1 : 0;
        trace.push_back(r.traceWall);
        traceCpu.push_back(r.traceCpu);
        if (!o.oursOnly) {
            std::vector<std::string> child{self,
                                           "--child-render",
                                           sceneFile.string(),
                                           std::to_string(o.width),
                                           std::to_string(o.height),
                                           std::to_string(threads),
                                           oursExr.string()};
            if (o.acceleration == Acceleration::Bvh) child.push_back("--bvh");
            process.push_back(runTimed(child, dir / "ours.log"));
        }
        ours = std::move(r.image);
    }
    Json j;
    j["threads"] = threads;
    j["ours"] = {{"load_s", medians(load)},
                 {"bvh_build_s", medians(build)},
                 {"setup_s", medians(setup)},
                 {"trace_s", medians(trace)},
                 {"trace_cpu_s", medians(traceCpu)}};
    j["ours"]["runs_with_threads_pinned"] = pinnedRuns;  // ready_threads.h
    if (o.oursOnly) return j;
    j["ours"]["whole_process_s"] = medians(process);
    j["povray"] = {{"trace_s", medians(povTrace)}, {"trace_cpu_s", medians(povTraceCpu)},
                   {"parse_s", medians(povParse)}, {"whole_process_s", medians(povProcess)}};
    const double ourTrace = bench::median(trace), ourBuild = bench::median(build), ourSetup = bench::median(setup);
    j["ratios"] = {
        {"trace", bench::median(povTrace) / ourTrace},
        {"trace_cpu", bench::median(povTraceCpu) / bench::median(traceCpu)},
        // The least disturbed run of each (the machine may be shared): min over min.
        {"trace_best",
         *std::min_element(povTrace.begin(), povTrace.end()) / *std::min_element(trace.begin(), trace.end())},
        {"trace_cpu_best", *std::min_element(povTraceCpu.begin(), povTraceCpu.end()) /
                               *std::min_element(traceCpu.begin(), traceCpu.end())},
        {"trace_vs_ours_build_setup_trace", bench::median(povTrace) / (ourBuild + ourSetup + ourTrace)},
        {"whole_process", bench::median(povProcess) / bench::median(process)},
    };
    const Image reference = readImage(povrayExr);
    const ImageComparison c = compareImages(scene.name, ours, reference, scene.thresholds);
    allPass = allPass && c.verdict == CompareVerdict::Pass;
    j["image"] = {{"verdict", toString(c.verdict)},     {"rms_error", c.rmsError},
                  {"max_error", c.maxError},            {"share_over", c.figure},
                  {"max_share_over", c.threshold},      {"tolerance", c.tolerance},
                  {"pixels_over", c.pixelsOver},        {"message", c.message}};
    return j;
}

void printRow(const std::string& scene, const Json& r) {
    auto m = [](const Json& x) { return x["median"].get<double>(); };
    std::cout << std::left << std::setw(16) << scene << std::right << std::setw(3) << r["threads"].get<int>() << std::fixed
              << std::setprecision(4);
    if (!r.contains("povray")) {
        std::cout << std::setw(10) << "-" << std::setw(10) << m(r["ours"]["trace_s"]) << std::setw(10)
                  << m(r["ours"]["bvh_build_s"]) << std::setw(9) << m(r["ours"]["setup_s"]) << "  (our trace CPU "
                  << m(r["ours"]["trace_cpu_s"]) << " s)\n"
                  << std::defaultfloat;
        return;
    }
    std::cout << std::setw(10) << m(r["povray"]["trace_s"]) << std::setw(10) << m(r["ours"]["trace_s"]) << std::setw(10)
              << m(r["ours"]["bvh_build_s"]) << std::setw(9) << m(r["ours"]["setup_s"]) << std::setprecision(1)
              << std::setw(8) << r["ratios"]["trace"].get<double>() << std::setw(8)
              << r["ratios"]["trace_cpu"].get<double>() << std::setw(8) << r["ratios"]["trace_cpu_best"].get<double>()
              << std::setw(8) << r["ratios"]["trace_vs_ours_build_setup_trace"].get<double>() << std::setprecision(3)
              << std::setw(9) << m(r["povray"]["whole_process_s"]) << std::setw(9) << m(r["ours"]["whole_process_s"])
              << std::setprecision(1) << std::setw(7) << r["ratios"]["whole_process"].get<double>() << "  "
              << r["image"]["verdict"].get<std::string>() << " (RMS " << std::setprecision(2) << std::scientific
              << r["image"]["rms_error"].get<double>() << ", max " << r["image"]["max_error"].get<double>() << ")\n"
              << std::defaultfloat;
}

// The rate of tracing alone (bench/tool/trace_limit.h) and, per thread count, the share of it
// the whole render reaches per core: the same primary and shadow rays over its trace time.
void addTraceLimit(const Options& o, const Scene& scene, Json& s) {
    const RayTracer tracer(scene, selectedIsa(), o.acceleration);
    const bench::TraceLimit limit = bench::measureTraceLimit(scene, tracer, o.width, o.height, o.repetitions);
    const double mega = 1e-6;
    s["trace_limit"] = {{"what", "RayTracer packet queries alone on prepared packets, one thread, no shading"},
                        {"primary_rays", limit.primaryRays},
                        {"shadow_rays", limit.shadowRays},
                        {"primary_s", limit.primarySeconds},
                        {"shadow_s", limit.shadowSeconds},
                        {"primary_rays_per_s", double(limit.primaryRays) / limit.primarySeconds},
                        {"shadow_rays_per_s", double(limit.shadowRays) / limit.shadowSeconds}};
    std::cout << std::fixed << std::setprecision(1) << "  tracing alone (" << s["acceleration"].get<std::string>()
              << "), 1 thread: primary " << mega * double(limit.primaryRays) / limit.primarySeconds
              << " M rays/s, shadow " << mega * double(limit.shadowRays) / limit.shadowSeconds << " M rays/s";
    const double embreeRate = limit.embreePrimarySeconds
                                  ? double(limit.rays()) / (*limit.embreePrimarySeconds + *limit.embreeShadowSeconds)
                                  : 0.0;
    if (limit.embreePrimarySeconds) {
        s["trace_limit"]["embree_alone"] = {
            {"what", "rtcIntersect16 / rtcOccluded16 on the same rays as prepared float packets, one thread"},
            {"primary_s", *limit.embreePrimarySeconds},
            {"shadow_s", *limit.embreeShadowSeconds},
            {"primary_rays_per_s", double(limit.primaryRays) / *limit.embreePrimarySeconds},
            {"shadow_rays_per_s", double(limit.shadowRays) / *limit.embreeShadowSeconds},
            {"queries_share", double(limit.rays()) / limit.seconds() / embreeRate}};
        std::cout << "; Embree alone: primary " << mega * double(limit.primaryRays) / *limit.embreePrimarySeconds
                  << ", shadow " << mega * double(limit.shadowRays) / *limit.embreeShadowSeconds
                  << " M rays/s (our queries " << 100.0 * double(limit.rays()) / limit.seconds() / embreeRate
                  << " % of it)";
    }
    for (Json& r : s["runs"]) {
        const int threads = r["threads"].get<int>();
        const double perCore = double(limit.rays()) / (r["ours"]["trace_s"]["median"].get<double>() * threads);
        const double share = perCore / (double(limit.rays()) / limit.seconds());
        r["trace_limit_share"] = {{"rays_per_s_per_core", perCore}, {"share", share}};
        std::cout << "; render wt " << threads << ": " << mega * perCore << " M rays/s per core, " << 100.0 * share
                  << " % of that";
        if (embreeRate > 0.0) {
            r["trace_limit_share"]["share_of_embree_alone"] = perCore / embreeRate;
            std::cout << " and " << 100.0 * perCore / embreeRate << " % of Embree alone";
        }
    }
    std::cout << "\n" << std::defaultfloat;
}

int run(const Options& o) {
    const std::string isa = runIsa();  // a bad SHADECHECK_ISA is a usage error before any work
    const bool ownWorkDir = o.workDir.empty();
    const std::filesystem::path work =
        ownWorkDir ? std::filesystem::temp_directory_path() / ("shadecheck-bench-render-" + std::to_string(getpid()))
                   : o.workDir;
    std::filesystem::create_directories(work);
    Json out;
    out["tool"] = "shadecheck_bench_render";
    out["cpu_model"] = cpuModel();
    out["isa"] = isa;
    out["width"] = o.width;
    out["height"] = o.height;
    out["repetitions"] = o.repetitions;
    out["statistic"] = "median over repetitions; POV-Ray and ours interleaved";
    out["scenes"] = Json::array();
    std::cout << "scene           wt  pov trace  our trace  our bvh our setup  ratio  cpu-r  cpu-b  +bvh,s  pov proc "
                 "our proc proc-r  image\n"
                 "(medians in s; ratio: trace wall, cpu-r: trace CPU, cpu-b: best CPU runs, +bvh,s: our BVH build and "
                 "set-up counted)\n";
    bool allPass = true;
    for (const auto& sceneFile : o.scenes) {
        Scene scene = loadScene(sceneFile);
        scene.width = o.width;
        scene.height = o.height;
        const std::filesystem::path dir = work / scene.name;
        std::filesystem::create_directories(dir);
        if (!o.oursOnly) writePovray(scene, dir / "scene.pov");
        Json s;
        s["name"] = scene.name;
        s["file"] = sceneFile.string();
        s["triangles"] = triangleCount(scene);
        s["acceleration"] = RayTracer(scene, selectedIsa(), o.acceleration).usesShapeList() ? "shape list" : "bvh";
        s["runs"] = Json::array();
        for (int threads : o.threads) {
            Json r = benchmarkThreads(o, sceneFile, scene, threads, dir, allPass);
            printRow(scene.name.substr(0, 15), r);
            s["runs"].push_back(std::move(r));
        }
        addTraceLimit(o, scene, s);
        out["scenes"].push_back(std::move(s));
    }
    if (!o.json.empty()) {
        std::ofstream f(o.json);
        f << out.dump(2) << "\n";
        if (!f) throw std::runtime_error(o.json.string() + ": cannot write the JSON");
    } else {
        std::cout << out.dump(2) << "\n";
    }
    if (ownWorkDir) std::filesystem::remove_all(work);
    return allPass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
        if (!args.empty() && args[0] == "--child-render") return childRender(args);
        return run(parseArguments(args));
    } catch (...) {
        return reportFailure("shadecheck_bench_render", std::cerr);
    }
}
