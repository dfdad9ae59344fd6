// The reference-values file: pinned (model, parameters, wi, wo, value) records in JSON
// (docs/report-schema.md, "Reference values"), read with messages naming the file, the JSON path
// and the value, and written through io/atomic_file.h.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "validators/pinned_values.h"

namespace shadecheck {

inline constexpr const char* kReferenceValuesFormat = "shadecheck-reference-values";
inline constexpr int kReferenceValuesVersion = 1;

// A malformed file: "pinned.json: $.records[3].wi: expected 3 numbers, got \"up\"".
class ReferenceValuesError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// Each record's `where` is "<file>: $.records[i]".
std::vector<PinnedValue> readReferenceValues(const std::filesystem::path& path);

std::string referenceValuesJson(const std::vector<PinnedValue>& values);

// Throws FileWriteError naming the file.
void writeReferenceValues(const std::filesystem::path& path, const std::vector<PinnedValue>& values);

}  // namespace shadecheck
