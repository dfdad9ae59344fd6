// Loading a plugin shared library (shadecheck/plugin.h) and turning its models into
// ModelHandles. Loading checks the ABI version and every description before anything runs.
#pragma once

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "models/model_handle.h"
#include "models/registry.h"

#include "shadecheck/plugin.h"

namespace shadecheck {

// Bad plugin: missing file or symbol, wrong ABI version, malformed description. The message
// names the library, and the symbol or field.
class PluginError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// The last call into the plugin, kept where the parent process can read it after a crash.
struct PluginCallRecord {
    char function[16];
    double arguments[9];
    unsigned long long calls;
};

class PluginLibrary : public std::enable_shared_from_this<PluginLibrary> {
public:
    // dlopen()s the library; throws PluginError.
    static std::shared_ptr<PluginLibrary> open(const std::filesystem::path& path);
    ~PluginLibrary();
    PluginLibrary(const PluginLibrary&) = delete;
    PluginLibrary& operator=(const PluginLibrary&) = delete;

    const std::filesystem::path& path() const { return path_; }

    // One registry entry per plugin model: its claims, schema and presets, and a factory whose
    // handles call into the plugin, writing each call's inputs to `record` first (may be null).
    std::vector<ModelEntry> models(PluginCallRecord* record = nullptr) const;

private:
    PluginLibrary(std::filesystem::path path, void* handle, std::vector<sc_model> models);
    std::filesystem::path path_;
    void* handle_;
    std::vector<sc_model> models_;  // copied from the library (its strings and functions stay in it)
};

}  // namespace shadecheck
