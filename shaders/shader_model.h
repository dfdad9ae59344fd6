// A BRDF Explorer file as a model the validators run: the shader compiled once, f evaluated on a
// Vulkan device (lavapipe by default), judged at float32 (what the shader computes in). pdf and
// sample are the cosine-weighted hemisphere's, with the shader's f, as for a plugin without a
// sampler; the file's isFunc sampler is not used yet.
#pragma once

#include <memory>
#include <string>

#include "models/registry.h"
#include "shaders/brdf_explorer_file.h"
#include "shaders/vulkan_evaluator.h"

namespace shadecheck::shaders {

// The model: named after the file ("ggx" for ggx.brdf), tagged "shader", claiming what `claims`
// says (a .brdf file claims nothing). Its presets: the defaults ("typical") and each end of every
// parameter's range. Compiles the shader and opens the device now: throws ShaderCompileError
// (naming the file and line), VulkanDeviceNotFound, VulkanError.
ModelEntry brdfExplorerModel(const BrdfExplorerFile& file, const Claims& claims, const std::string& device);

}  // namespace shadecheck::shaders
