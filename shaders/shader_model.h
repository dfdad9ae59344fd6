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

// Where a shader model evaluates. InProcess: compiled and put on its device now. InWorkers: only
// compiled and its device looked up (so a compile error or a missing device is reported before
// any case runs), no device opened and no pipeline made, and create() throws: the process that
// runs the cases (a worker, one per case) loads it InProcess, so a driver that crashes or hangs
// making the pipeline fails those cases and not the whole run.
enum class ShaderPlacement { InProcess, InWorkers };

// The program as a model with this description and these presets (the defaults as "typical"
// when there are none; each end of every parameter's range is added), on the device `deviceName`
// names (an index, a name or its start; empty: lavapipe), which its summary names with its driver.
// Compiles the shader and opens the device now: throws ShaderCompileError (naming the file and line),
// VulkanDeviceNotFound, VulkanError.
ModelEntry shaderModel(const ShaderProgram& program, ModelInfo info, std::vector<Preset> presets,
                       const std::string& deviceName, ShaderPlacement placement = ShaderPlacement::InProcess);

// A BRDF Explorer file: named after the file ("ggx" for ggx.brdf), tagged "shader", claiming
// what `claims` says (a .brdf file claims nothing).
ModelEntry brdfExplorerModel(const BrdfExplorerFile& file, const Claims& claims, const std::string& device,
                             ShaderPlacement placement = ShaderPlacement::InProcess);

// A plain GLSL or HLSL file with its description (shaders/shader_file.h), tagged "shader" and
// "glsl" or "hlsl".
ModelEntry shaderFileModel(const ShaderFile& file, const std::string& device,
                           ShaderPlacement placement = ShaderPlacement::InProcess);

}  // namespace shadecheck::shaders
