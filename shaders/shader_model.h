// Shading code as a model the validators run: the shader compiled once, evaluated on a Vulkan
// device (lavapipe by default), judged at float32 (what the shader computes in). A program with
// a sampler (plain GLSL's pdf and sampleBrdf) is sampled by its own; any other is sampled from
// the cosine-weighted hemisphere, with the shader's f, as a plugin without a sampler is.
#pragma once

#include <string>
#include <vector>

#include "models/registry.h"
#include "shaders/brdf_explorer_file.h"
#include "shaders/shader_file.h"
#include "shaders/vulkan_evaluator.h"

namespace shadecheck::shaders {

// The program as a model with this description and these presets (the defaults as "typical"
// when there are none; each end of every parameter's range is added), on the device `deviceName`
// names (an index, a name or its start; empty: lavapipe), which its summary names with its driver.
// Compiles the shader and opens the device now: throws ShaderCompileError (naming the file and line),
// VulkanDeviceNotFound, VulkanError.
ModelEntry shaderModel(const ShaderProgram& program, ModelInfo info, std::vector<Preset> presets,
                       const std::string& deviceName);

// A BRDF Explorer file: named after the file ("ggx" for ggx.brdf), tagged "shader", claiming
// what `claims` says (a .brdf file claims nothing).
ModelEntry brdfExplorerModel(const BrdfExplorerFile& file, const Claims& claims, const std::string& device);

// A plain GLSL or HLSL file with its description (shaders/shader_file.h), tagged "shader" and
// "glsl" or "hlsl".
ModelEntry shaderFileModel(const ShaderFile& file, const std::string& device);

}  // namespace shadecheck::shaders
