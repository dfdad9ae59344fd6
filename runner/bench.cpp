#include "runner/bench.h"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/child_process.h"
#include "report/build_info_json.h"
#include "report/report.h"
#include "report/trade_document.h"
#include "runner/install_layout.h"
#include "runner/outputs.h"

namespace shadecheck::runner {
namespace {

namespace fs = std::filesystem;

// The folder holding the executable `name`: --bench-dir, else beside shadecheck (an install),
// else the build tree's bench/. Empty when none has it.
fs::path findExecutable(const std::string& name, const fs::path& benchDir) {
    if (!benchDir.empty()) return fs::exists(benchDir / name) ? benchDir / name : fs::path();
    for (const fs::path& dir : {executableDir(), fs::path(SHADECHECK_BENCH_DIR)})
        if (!dir.empty() && fs::exists(dir / name)) return dir / name;
    return {};
}

// Runs argv with this process's standard output and error (progress shows as it comes) and in
// its process group (Ctrl-C stops it too); the exit code, or 128 + the signal.
int spawnAndWait(const std::vector<std::string>& argv, std::ostream& err) {
    const ChildExit child = runChild({.argv = argv, .output = ChildProcess::Output::Ours, .ownProcessGroup = false});
    if (child.kind == ChildExit::Kind::SpawnFailed) err << "shadecheck bench: cannot start " << child.errorOutput << "\n";
    return child.shellStatus();
}

nlohmann::json readJson(const fs::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return nlohmann::json::parse(text.str());
}

// Plain timed tools (they time whole processes, so not Google Benchmark): --json, --repetitions.
constexpr const char* kTimedTools[] = {"shadecheck_bench_render", "shadecheck_bench_scaling"};

bool isTimedTool(const std::string& name) {
    return std::find(std::begin(kTimedTools), std::end(kTimedTools), name) != std::end(kTimedTools);
}

}  // namespace

std::vector<std::string> defaultSuites() {
    std::vector<std::string> suites = {"shadecheck_bench"};
    suites.push_back("shadecheck_bench_batch");  // every kernel ISA this CPU has; it says which it skipped
    suites.push_back("shadecheck_bench_measured");
    suites.push_back("shadecheck_bench_validators");
    return suites;
}

int runBench(const BenchOptions& options, std::ostream& out, std::ostream& err) {
    const bool runTrade = options.trade || options.all;
    const bool runTools = options.render || options.all;
    const bool runSuites = options.all || options.suites || !options.only.empty() || (!runTrade && !runTools);
    const std::vector<std::string> suites = options.only.empty() ? defaultSuites() : options.only;
    // Find everything first: a missing executable is bad usage, reported before any work.
    std::vector<std::pair<std::string, fs::path>> plan;
    if (runSuites)
        for (const auto& s : suites) plan.push_back({s, findExecutable(s, options.benchDir)});
    if (runTrade) plan.push_back({"shadecheck_trade", findExecutable("shadecheck_trade", options.benchDir)});
    if (runTools)
        for (const char* tool : kTimedTools) plan.push_back({tool, findExecutable(tool, options.benchDir)});
    if (auto refused = refusedOutputs({.json = options.json}, {}, err, "shadecheck bench")) return *refused;
    for (const auto& [name, path] : plan)
        if (path.empty()) {
            err << "shadecheck bench: cannot find the executable '" << name << "' "
                << (options.benchDir.empty() ? "beside shadecheck or in " + std::string(SHADECHECK_BENCH_DIR)
                                             : "in --bench-dir " + options.benchDir.string())
                << " (build it, e.g. cmake --build build/release --target " << name << ", or pass --bench-dir)\n";
            return 2;
        }

    const fs::path work = fs::temp_directory_path() / ("shadecheck-bench-" + std::to_string(::getpid()));
    fs::create_directories(work);
    nlohmann::json results = nlohmann::json::array();
    nlohmann::json trade = nullptr;
    int failures = 0;
    for (const auto& [name, path] : plan) {
        const fs::path output = work / (name + ".json");
        std::vector<std::string> argv = {path.string()};
        if (name == "shadecheck_trade") {
            if (options.quick) argv.push_back("--quick");
            if (!options.filter.empty()) argv.insert(argv.end(), {"--filter", options.filter});
            if (!options.references.empty()) argv.insert(argv.end(), {"--references", options.references.string()});
            argv.insert(argv.end(), {"--json", output.string()});
        } else if (isTimedTool(name)) {
            if (options.quick) argv.insert(argv.end(), {"--repetitions", "1"});
            argv.insert(argv.end(), {"--json", output.string()});
        } else {
            argv.push_back("--benchmark_out=" + output.string());
            argv.push_back("--benchmark_out_format=json");
            if (!options.filter.empty()) argv.push_back("--benchmark_filter=" + options.filter);
            if (options.quick) argv.push_back("--benchmark_min_time=0.01");
        }
        out << "== " << name << "\n" << std::flush;
        const int code = spawnAndWait(argv, err);
        nlohmann::json record = {{"name", name}, {"executable", path.string()}, {"exitCode", code}};
        if (code != 0) {
            err << "shadecheck bench: " << name << " exited with " << code << "\n";
            ++failures;
        } else if (name == "shadecheck_trade") {
            try {
                trade = nlohmann::json::parse(readTradeDocument(output));
            } catch (const std::exception& e) {
                err << "shadecheck bench: " << e.what() << "\n";
                ++failures;
            }
        } else {
            try {
                record["results"] = readJson(output);
            } catch (const std::exception& e) {
                err << "shadecheck bench: " << output.string() << ": " << e.what() << "\n";
                ++failures;
            }
        }
        if (name != "shadecheck_trade") results.push_back(record);
    }
    fs::remove_all(work);
    if (!options.json.empty()) {
        nlohmann::json combined = {
            {"schema", "shadecheck-bench"},
            {"schemaVersion", 1},
            {"createdAt", utcTimestamp()},
            {"build", buildJson(buildInfo())},
            {"machine", machineJson(machineInfo())},
            {"suites", results},
            {"trade", trade}};
        const auto unwritten =
            exitCodeIfItThrows("shadecheck bench", err, [&] { writeFileAtomically(options.json, combined.dump(2) + "\n"); });
        if (unwritten) return *unwritten;
        out << "results: " << options.json.string() << "\n";
    }
    return failures == 0 ? 0 : 3;
}

}  // namespace shadecheck::runner
