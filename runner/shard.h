// Splitting a suite across machines: `--shard i/n` (1-based), or GoogleTest's
// GTEST_SHARD_INDEX (0-based) and GTEST_TOTAL_SHARDS, so a sharded CI matrix gives the same
// verdicts as one run: case k of the full enumeration belongs to shard k mod n.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace shadecheck::runner {

struct Shard {
    int index = 0;  // 0-based
    int count = 1;

    bool owns(std::size_t caseNumber) const { return static_cast<int>(caseNumber % static_cast<std::size_t>(count)) == index; }
    std::string text() const { return std::to_string(index + 1) + "/" + std::to_string(count); }
};

// Parses "i/n" with 1 ≤ i ≤ n; nullopt (and a message in `error`) when malformed.
std::optional<Shard> parseShard(std::string_view text, std::string& error);

// --shard when given, else the GoogleTest variables, else the whole suite.
std::optional<Shard> resolveShard(const std::string& option, std::string& error);

}  // namespace shadecheck::runner
