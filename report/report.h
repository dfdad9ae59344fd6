// A validation report: every result record of a run, with the metadata that lets someone who was
// not there reproduce it (machine, compiler, flags, commit, tier, seed, shard).
#pragma once

#include <cstdint>
#include <string_view>
#include <string>
#include <vector>

#include "report/build_info.h"
#include "validators/result.h"

namespace shadecheck {

// Bumped whenever a field changes meaning or disappears (docs/report-schema.md).
inline constexpr int kReportSchemaVersion = 1;

struct ReportMetadata {
    std::string tool = "shadecheck";
    std::string tier;
    std::uint64_t seed = 0;
    std::string shard = "1/1";  // "i/n" of a sharded run
    std::string createdAt;      // ISO 8601, UTC
    double wallSeconds = 0.0;
    BuildInfo build;
    MachineInfo machine;
    // The whole run this shard is part of, so a merge can prove it has every case: how many cases
    // the unsharded selection holds and a digest of their keys (enumerationOf). Zero and empty
    // when the run does not record it.
    std::uint64_t enumerationCases = 0;
    std::string enumerationDigest;
};

// "model/preset/validator": one case's key in an enumeration.
std::string caseKey(const ValidationResult& r);

struct Enumeration {
    std::uint64_t cases = 0;
    std::string digest;  // FNV-1a 64 of the sorted keys, one per line, as 16 hex digits
};
Enumeration enumerationOf(std::vector<std::string> keys);

struct Report {
    ReportMetadata meta;
    std::vector<ValidationResult> results;
};

struct VerdictCounts {
    int pass = 0, fail = 0, expectedFailure = 0, unexpectedPass = 0, error = 0;
    int total() const { return pass + fail + expectedFailure + unexpectedPass + error; }
};

VerdictCounts countVerdicts(const std::vector<ValidationResult>& results);

// The current time as ISO 8601 UTC, for ReportMetadata::createdAt.
std::string utcTimestamp();

}  // namespace shadecheck
