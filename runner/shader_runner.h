// `shadecheck validate --brdf-explorer FILE` and `--glsl FILE`: the file's BRDF compiled and evaluated on a Vulkan
// device (lavapipe by default), run through the selected validators and the differential check in
// this process, with reproduce lines that name the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "models/registry.h"
#include "runner/differential.h"
#include "runner/run_cases.h"
#include "validators/result.h"

namespace shadecheck::runner {

struct ShaderRunOptions {
    std::filesystem::path brdfExplorer;  // a BRDF Explorer .brdf file
    std::filesystem::path glsl;          // or a plain GLSL file (with FILE.json beside it)
    std::string claims;                  // --brdf-explorer: "reciprocal,energy-conserving,isotropic"; empty: none
    std::string vulkanDevice;            // an index or a name; empty: lavapipe

    bool given() const { return !brdfExplorer.empty() || !glsl.empty(); }
    // The shader file given.
    const std::filesystem::path& file() const { return glsl.empty() ? brdfExplorer : glsl; }
};

// The claims a comma-separated list states: reciprocal, energy-conserving, isotropic, delta; none
// for an empty list (a .brdf file claims nothing). Throws std::invalid_argument (bad usage)
// naming an unknown one.
Claims parseClaims(const std::string& text);

// The file's model on its device. Throws std::invalid_argument for both files or --claims with
// --glsl (whose claims are in its description), ShaderFileError or ShaderCompileError (bad input,
// naming the file and line), VulkanDeviceNotFound (bad usage), VulkanError.
ModelEntry loadShaderModel(const ShaderRunOptions& options);

// Makes a reproduce line of the suite ("shadecheck validate --model ...") name the shader file,
// its claims and its device.
std::string withShaderSource(const std::string& reproduce, const ShaderRunOptions& options);

}  // namespace shadecheck::runner
