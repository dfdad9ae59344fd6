// `shadecheck validate`: runs the property validators on built-in models (or a plugin's), one
// line per result with its worst case and the command that reproduces it alone, and writes the
// requested reports.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include "runner/differential.h"
#include "runner/shader_runner.h"
#include "runner/outputs.h"
#include "runner/run_cases.h"

namespace shadecheck::runner {

struct ValidateOptions {
    Selection selection;
    std::optional<std::uint64_t> seed;  // empty: derived from (validator, model, preset)
    std::string tier = "quick";
    std::string shard;                  // "i/n"; empty: GTEST_SHARD_INDEX/GTEST_TOTAL_SHARDS or all
    std::string precision;              // float64, float32, float16; empty: float64, or a plugin's own
    std::filesystem::path plugin;       // a plugin library instead of the built-in models
    double pluginTimeoutSeconds = 120;  // per child process
    double pluginMemoryMiB = 8192;      // address space per child process
    bool verbose = false;               // print notes, measures and curves too
    OutputOptions outputs;
    DifferentialOptions differential;   // --reference, --map, ...: the differential check
    ShaderRunOptions shader;            // --brdf-explorer, --claims, --vulkan-device: a shader instead
};

// Exit codes (DESIGN.md, "The gate"): 0 every verdict as expected, 1 a verdict failed,
// 2 bad input or usage (an unknown model, preset, validator or tier is named), 3 internal error.
int runValidate(const ValidateOptions& options, const std::filesystem::path& self, std::ostream& out,
                std::ostream& err);

}  // namespace shadecheck::runner
