// --seed on validate and report: a decimal integer in [0, 2^64 − 1], nothing else. A negative or
// too large value is refused (exit 2) rather than wrapped to some other seed.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace shadecheck::cli {

void addSeedOption(CLI::App& command, std::optional<std::uint64_t>& seed, const std::string& description);

}  // namespace shadecheck::cli
