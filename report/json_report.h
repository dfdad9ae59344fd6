// The JSON form of a report (schema in docs/report-schema.md): writing, and reading back for
// merging shards, with errors that name the file and the JSON path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/exit_status.h"
#include "report/report.h"

namespace shadecheck {

class ReportFormatError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

std::string toJsonText(const Report& report);

// `sourceName` (usually the file name) prefixes every error message.
Report parseJsonReport(std::string_view text, const std::string& sourceName);

// Reports this large are refused unread: the main job's full tier writes about 10 MiB.
inline constexpr std::uintmax_t kMaxReportFileBytes = 1ull << 30;

Report readJsonReport(const std::filesystem::path& path);

// One result record as a single line of JSON, and back: the wire format between the plugin
// worker process and the parent.
std::string resultToJsonLine(const ValidationResult& result);
ValidationResult parseResultJsonLine(std::string_view line, const std::string& sourceName);

}  // namespace shadecheck
