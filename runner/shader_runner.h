// `shadecheck validate --brdf-explorer FILE`, `--glsl FILE` and `--hlsl FILE`: the file's BRDF compiled and
// evaluated on a Vulkan device (lavapipe by default), run through the selected validators, each
// (model, preset) in a child process of its own (a driver that crashes or hangs on the user's
// shader fails that case and the run goes on), and through the differential check (in a child
// too: runner/differential.h), with reproduce lines that name the file.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "models/registry.h"
#include "runner/run_cases.h"
#include "shaders/shader_model.h"
#include "validators/result.h"
#include "validators/suite.h"

namespace shadecheck::runner {

struct ShaderRunOptions {
    std::filesystem::path brdfExplorer;  // a BRDF Explorer .brdf file
    std::filesystem::path glsl;          // or a plain GLSL file (with FILE.json beside it)
    std::filesystem::path hlsl;          // or a plain HLSL file (with FILE.json beside it)
    std::string claims;                  // --brdf-explorer: "reciprocal,energy-conserving,isotropic"; empty: none
    std::string vulkanDevice;            // an index or a name; empty: lavapipe

    // How many of the three files are given (one at a time).
    int filesGiven() const { return !brdfExplorer.empty() + !glsl.empty() + !hlsl.empty(); }
    bool given() const { return filesGiven() > 0; }
    // The plain file (--glsl or --hlsl), empty for a .brdf file.
    const std::filesystem::path& plainFile() const { return glsl.empty() ? hlsl : glsl; }
    // The shader file given.
    const std::filesystem::path& file() const { return plainFile().empty() ? brdfExplorer : plainFile(); }
};

// The options as a worker is handed them (both workers, the validators' and the differential's).
nlohmann::json shaderRunOptionsJson(const ShaderRunOptions& options);
ShaderRunOptions shaderRunOptionsFromJson(const nlohmann::json& json);

// The claims a comma-separated list states: reciprocal, energy-conserving, isotropic, delta; none
// for an empty list (a .brdf file claims nothing). Throws std::invalid_argument (bad usage)
// naming an unknown one.
Claims parseClaims(const std::string& text);

// The file's model, on its device (InProcess: a worker) or only compiled with its device looked
// up (InWorkers: the parent, which enumerates the cases its workers run). Throws
// std::invalid_argument for two files or --claims with a plain file (whose claims are in its
// description), ShaderFileError or ShaderCompileError (bad input, naming the file and line),
// VulkanDeviceNotFound (bad usage), VulkanError.
ModelEntry loadShaderModel(const ShaderRunOptions& options,
                           shaders::ShaderPlacement placement = shaders::ShaderPlacement::InProcess);

// The results of `cases` (of the model loadShaderModel gave), in their order: the cases of each
// run of consecutive ones with the same preset in one child process (`self __shader-worker`),
// which loads the model again, each within `timeout`. A case whose child died, hung or exited
// early gets a failed verdict naming how (crashResult); the cases after it run in a new child.
std::vector<ValidationResult> runShaderCases(const ShaderRunOptions& options, const std::vector<SuiteCase>& cases,
                                             Tier tier, std::optional<std::uint64_t> seed,
                                             std::optional<DeclaredPrecision> precision,
                                             std::chrono::milliseconds timeout, const std::filesystem::path& self);

// The hidden `shadecheck __shader-worker` entry point run in the child.
int runShaderWorker(int argc, char** argv);

// The note every result of a shader carries: what it is and the Vulkan device and driver it ran
// on ("shader: GLSL file ggx.glsl on llvmpipe (LLVM 15.0.6, 256 bits), driver llvmpipe Mesa ...").
std::string shaderNote(const ModelEntry& shader);

// Makes a reproduce line of the suite ("shadecheck validate --model ...") name the shader file,
// its claims and its device.
std::string withShaderSource(const std::string& reproduce, const ShaderRunOptions& options);

}  // namespace shadecheck::runner
