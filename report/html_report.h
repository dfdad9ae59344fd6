// The HTML report: one self-contained folder that works offline (index.html, the report data as
// a script, the charting libraries copied from report/web, and any images), with a summary table
// of model × property and, per model, its lobes, curves and results.
#pragma once

#include <filesystem>
#include <vector>

#include "report/lobes.h"
#include "report/report.h"

namespace shadecheck {

// An image shown in the report (a reference render, POV-Ray's, a difference image).
struct ReportImage {
    std::string group;    // e.g. the scene name
    std::string caption;  // "ours", "POV-Ray", "difference"
    std::filesystem::path file;
};

struct HtmlReportInput {
    Report report;
    std::vector<ModelLobes> lobes;
    std::vector<ReportImage> images;
    // Folder holding vega.min.js, vega-lite.min.js, vega-embed.min.js, app.js and style.css.
    std::filesystem::path assetsDir;
    // A speed/accuracy trade document (report/trade_document.h, already checked), drawn as one
    // time-vs-error scatter per axis with its Pareto front; empty: no such section.
    std::string tradeJson;
};

// Writes the folder beside `outputDir` under a temporary name, then swaps it into place, so an
// interrupted run never leaves a half-written report over a good one. Throws FileWriteError.
void writeHtmlReport(const HtmlReportInput& input, const std::filesystem::path& outputDir);

// Throws OutputRefused (io/atomic_file.h) when writeHtmlReport would refuse `outputDir`: a file, a
// symbolic link, or a folder that is not a report shadecheck wrote. Call it before any work.
void checkHtmlReportReplaceable(const std::filesystem::path& outputDir);

// Where the report assets are: $SHADECHECK_ASSETS if set, else <exe>/../share/shadecheck/report,
// else the build tree's copy.
std::filesystem::path defaultReportAssetsDir();

}  // namespace shadecheck
