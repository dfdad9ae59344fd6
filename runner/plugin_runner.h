// Validating a user's plugin with every validator, each (model, preset) in a child process of
// its own: a crash, abort, hang or stack overflow becomes that case's failed verdict with the
// signal and the last input, and the run goes on.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "models/precision.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck::runner {

struct PluginRunOptions {
    std::filesystem::path plugin;
    std::string model;      // empty: every model of the plugin
    std::string preset;     // empty: every preset
    std::string validator;  // empty: every validator
    Tier tier = Tier::Quick;
    std::optional<std::uint64_t> seed;
    std::optional<DeclaredPrecision> precision;  // declared for every model, over the plugin's own
    std::chrono::milliseconds timeout{120000};  // per child process
    std::filesystem::path self;                 // the shadecheck executable, run as the worker
};

// A model a plugin declares, with its presets.
struct PluginModel {
    std::string name;
    std::vector<std::string> presets;
    std::string precision;  // what it declares: float64, float32 or float16
};

// The plugin's models, asked of it in a child process. Throws PluginError when the library
// cannot be loaded at all (missing, no symbol, wrong ABI), with the child's last words.
std::vector<PluginModel> describePlugin(const PluginRunOptions& options);

// Throws PluginError as describePlugin does.
std::vector<ValidationResult> validatePlugin(const PluginRunOptions& options);

// The hidden `shadecheck __plugin-worker` entry point run in the child.
int runPluginWorker(int argc, char** argv);

// The address space each plugin worker started from here may use (SHADECHECK_PLUGIN_MEMORY, in
// bytes): the worker limits itself (RLIMIT_AS) before it loads the plugin, so a plugin that
// allocates without bound gets a failed allocation rather than the machine's memory.
void setPluginMemoryLimit(std::uint64_t bytes);

}  // namespace shadecheck::runner
