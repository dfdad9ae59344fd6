// The report files a run writes (JSON, JUnit XML, Markdown, the HTML folder), each written to a
// temporary name and moved into place.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cli/shard.h"
#include "report/html_report.h"
#include "report/report.h"
#include "validators/config.h"

namespace shadecheck::cli {

struct OutputOptions {
    std::filesystem::path json, junit, markdown, html;  // empty: not written
};

Report makeReport(std::vector<ValidationResult> results, Tier tier, std::uint64_t seed, const Shard& shard,
                  double wallSeconds);

// Lobe slices of each built-in model that has results, at its typical preset.
std::vector<ModelLobes> lobesFor(const std::vector<ValidationResult>& results);

// Throws FileWriteError naming the file.
// `tradeJson`: a checked trade document (report/trade_document.h) for the HTML report's
// speed/accuracy plot, or empty.
void writeOutputs(const Report& report, const OutputOptions& options, const std::vector<ReportImage>& images = {},
                  const std::string& tradeJson = {});

// 0 when every verdict is acceptable, 1 when one failed, 3 when one is an error of the run.
int exitCodeFor(const std::vector<ValidationResult>& results);

}  // namespace shadecheck::cli
