// `shadecheck validate --reference ...`: the differential check of a candidate (a built-in model,
// a plugin's or a shader's, those two evaluated in a child process) against a built-in reference model
// with a parameter map, a MERL table, or a file of pinned reference values; and writing such a
// file from a model (--write-reference-values).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "runner/plugin_runner.h"
#include "runner/shader_runner.h"
#include "validators/config.h"
#include "validators/pinned_values.h"
#include "validators/result.h"

namespace shadecheck::runner {

struct DifferentialOptions {
    std::string reference;                     // a built-in model name
    std::filesystem::path referenceTable;      // a MERL .binary file
    std::filesystem::path referenceValues;     // a reference-values JSON file
    std::filesystem::path writeReferenceValues;
    std::size_t pinCount = kDefaultPinCount;   // direction pairs written per parameter setting
    std::string map;                           // "alpha=roughness^2, eta=1.5"
    std::optional<double> tolerance;           // default differentialTolerance(the candidate's precision)
    bool evalOnly = false;                     // compare eval only (not pdf and sampling)

    bool comparing() const { return !reference.empty() || !referenceTable.empty() || !referenceValues.empty(); }
};

// Bad input: an unknown reference, a map that does not parse or leaves the reference's range, a
// malformed file. The message names the option, the file or the value; the command exits 2.
class DifferentialInputError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// Checks the options that need no model (one reference kind, a tolerance > 0, a map that
// parses); throws DifferentialInputError.
void checkDifferentialOptions(const DifferentialOptions& options);

// The differential results for a built-in candidate `model` (required) at `preset` (empty: all).
std::vector<ValidationResult> runBuiltinDifferential(const DifferentialOptions& options, const std::string& model,
                                                     const std::string& preset, Tier tier,
                                                     std::optional<std::uint64_t> seed);

// The same for each model of a plugin (or `plugin.model`), each in a child process of its own: a
// crash or hang is that model's failed verdict. Throws DifferentialInputError for bad input
// found in the child, PluginError when the library cannot be loaded.
std::vector<ValidationResult> runPluginDifferential(const DifferentialOptions& options,
                                                    const PluginRunOptions& plugin);

// The differential result of a shader's model (named `model`, at `preset`, empty: all) in a child
// process (`self __plugin-worker --differential - REQUEST`, which loads the shader again), within
// `timeout`: a crash or hang is its failed verdict. Throws DifferentialInputError for bad input
// found in the child.
ValidationResult runShaderDifferential(const DifferentialOptions& options, const ShaderRunOptions& shader,
                                       const std::string& model, const std::string& preset, Tier tier,
                                       std::optional<std::uint64_t> seed, std::chrono::milliseconds timeout,
                                       const std::filesystem::path& self);

// Writes the reference-values file of a built-in model (or a plugin's or a shader's, in a child
// process; a shader's that fails throws std::runtime_error).
void writeBuiltinReferenceValues(const DifferentialOptions& options, const std::string& model,
                                 const std::string& preset, Tier tier, std::optional<std::uint64_t> seed);
void writePluginReferenceValues(const DifferentialOptions& options, const PluginRunOptions& plugin);
void writeShaderReferenceValues(const DifferentialOptions& options, const ShaderRunOptions& shader,
                                const std::string& preset, Tier tier, std::optional<std::uint64_t> seed,
                                std::chrono::milliseconds timeout, const std::filesystem::path& self);

// The child's side: `shadecheck __plugin-worker --differential LIB|- REQUEST-JSON`.
int runDifferentialWorker(int argc, char** argv);

}  // namespace shadecheck::runner
