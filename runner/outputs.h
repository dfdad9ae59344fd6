// The report files a run writes (JSON, JUnit XML, Markdown, the HTML folder), each written to a
// temporary name and moved into place.
#pragma once

#include <filesystem>
#include <optional>
#include <ostream>
#include <string_view>
#include <string>
#include <vector>

#include "report/html_report.h"
#include "report/report.h"
#include "runner/shard.h"
#include "validators/config.h"
#include "validators/suite.h"

namespace shadecheck::runner {

struct OutputOptions {
    std::filesystem::path json{}, junit{}, markdown{}, html{};  // empty: not written
};

// `enumeration`: the whole (unsharded) run's cases, which a merge of shards must cover.
Report makeReport(std::vector<ValidationResult> results, Tier tier, std::uint64_t seed, const Shard& shard,
                  double wallSeconds, const Enumeration& enumeration = {});

// The enumeration of built-in cases, plus the keys in `more` (scene comparisons).
Enumeration enumerationOfCases(const std::vector<SuiteCase>& cases, const std::vector<std::string>& more = {});

// Lobe slices of each built-in model that has results, at its typical preset.
std::vector<ModelLobes> lobesFor(const std::vector<ValidationResult>& results);

// Throws OutputRefused (io/atomic_file.h: exit 2) when an output may not be written: a symbolic
// link, a device, a folder that is not a report shadecheck wrote, or one of `inputs`. Commands call
// it before any work, so a refused output costs nothing.
void checkOutputs(const OutputOptions& options, const std::vector<std::filesystem::path>& inputs = {});

// checkOutputs for a command: prints a refusal after "`command`: " and returns 2; nullopt when
// every output may be written.
std::optional<int> refusedOutputs(const OutputOptions& options, const std::vector<std::filesystem::path>& inputs,
                                  std::ostream& err, std::string_view command);

// Writes every output given, each on its own: one that cannot be written does not stop the others.
// Then throws FileWriteError (OutputRefused when every failure was a refusal) naming each that
// failed. `tradeJson`: a checked trade document (report/trade_document.h) for the HTML report's
// speed/accuracy plot, or empty.
void writeOutputs(const Report& report, const OutputOptions& options, const std::vector<ReportImage>& images = {},
                  const std::string& tradeJson = {});

// 0 when every verdict is acceptable, 1 when one failed, 3 when one is an error of the run.
int exitCodeFor(const std::vector<ValidationResult>& results);

}  // namespace shadecheck::runner
