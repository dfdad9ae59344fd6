// `shadecheck report --merge shard-*.json`: combines the JSON reports of a sharded run into one
// report (JSON, JUnit, Markdown, HTML), after checking that the shards cover the suite exactly
// once and come from the same suite version, tier and seed.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <stdexcept>
#include <vector>

#include "io/exit_status.h"
#include "report/report.h"

namespace shadecheck::runner {

class MergeError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// Throws MergeError naming the files and what disagrees (a shard missing or given twice, a case
// in two shards, different commits, tiers or seeds); ReportFormatError for an unreadable file.
Report mergeReports(const std::vector<std::filesystem::path>& files);

int runMerge(const std::vector<std::filesystem::path>& files, const std::filesystem::path& out, std::ostream& cout,
             std::ostream& err);

}  // namespace shadecheck::runner
