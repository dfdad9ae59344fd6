// `shadecheck report` and the main job: validate every built-in model at every preset, compare
// every reference scene with POV-Ray's render, and write the HTML report with report.json,
// junit.xml and summary.md beside it. Runs on built-in defaults with no configuration.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

namespace shadecheck::runner {

struct ReportOptions {
    std::filesystem::path out = "shadecheck-report";
    std::string tier = "quick";
    std::optional<std::uint64_t> seed;
    std::string shard;
    bool scenes = true;
    std::filesystem::path references;  // empty: the source tree's references/
    std::filesystem::path sceneTool;   // empty: the built shadecheck_scene
    std::filesystem::path trade;       // a trade JSON (shadecheck bench --trade --json) to plot; empty: none
};

int runReport(const ReportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace shadecheck::runner
