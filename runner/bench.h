// `shadecheck bench`: runs the Google Benchmark suites (bench/) as child processes with JSON
// output, and with --trade the speed/accuracy trade runner (shadecheck_trade), and combines their
// results into one JSON file (docs/report-schema.md, "The bench JSON").
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace shadecheck::runner {

struct BenchOptions {
    std::string filter;                 // passed to the suites as --benchmark_filter, to the trade as --filter
    bool trade = false;                 // run the trade runner (alone, unless `suites` is also set)
    bool suites = false;                // with --trade: run the suites too
    bool render = false;                // also the timed tools: ours vs POV-Ray, and the scaling fits
    bool all = false;                   // the suites, the trade, the timed tools
    bool quick = false;                 // trade --quick; suites with --benchmark_min_time=0.01
    std::vector<std::string> only;      // suite executables to run (default: every one this CPU can run)
    std::filesystem::path benchDir;     // where the executables are (default: beside shadecheck, else the build tree)
    std::filesystem::path json;         // the combined results (empty: not written)
    std::filesystem::path references;   // for the trade's render axes (default: the trade runner's)
};

// The suites `shadecheck bench` runs by default on this CPU: the scalar suite, the batch suite of
// each instruction set the CPU has, the measured-BRDF suite, the validators' own cost.
std::vector<std::string> defaultSuites();

// 0 success, 2 bad usage or a missing executable, 3 a suite or the trade runner failed.
int runBench(const BenchOptions& options, std::ostream& out, std::ostream& err);

}  // namespace shadecheck::runner
