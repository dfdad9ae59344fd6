// A plain shader file, GLSL (FILE.glsl) or HLSL (FILE.hlsl), and its description (FILE.json
// beside it), as examples/glsl/README.md documents them:
//   - the code defines vec3 eval(vec3 wi, vec3 wo): f without the cosine, in the shading frame
//     (normal +z), wi toward the light, wo toward the viewer; and optionally both
//     float pdf(vec3 wi, vec3 wo) and bool sampleBrdf(vec2 u, vec3 wo, out vec3 wi, out float pdf)
//     (`sample` is a GLSL keyword); float3 and float2 in HLSL; it reads each parameter as a
//     uniform (GLSL) or a constant-buffer member (HLSL) of its name;
//   - the description is a JSON object with optional members "name", "summary", "citation",
//     "claims" (["reciprocal", "energy-conserving", "isotropic"]), "parameters" (objects
//     {"name", "type": "float" | "color" | "bool", "min", "max", "default", "description"}) and
//     "presets" (objects {"name", "values": {NAME: value}, "lossless", "note"}). Without it the
//     model has no parameters and claims nothing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/model.h"
#include "shaders/shader_source.h"

namespace shadecheck::shaders {

struct ShaderFile {
    std::string name;  // the description's, else the file's stem
    std::string summary;
    std::string citation;
    Claims claims{.reciprocal = false, .energyConserving = false, .isotropic = false, .hasDeltaLobe = false};
    ShaderProgram program;
    std::vector<Preset> presets;  // as described; none when the description gives none
};

// FILE.json for FILE.glsl or FILE.hlsl.
std::filesystem::path descriptionPath(const std::filesystem::path& shaderFile);

// Reads `file` (HLSL when its name ends in .hlsl, else GLSL) and its description, when there is
// one. Throws ShaderFileError naming the file and the line (the code) or the JSON Pointer (the
// description) of the problem.
ShaderFile readShaderFile(const std::filesystem::path& file);

// Parses the code of `file`, in `language`, and the description text read from
// `descriptionFile` (none: no description).
ShaderFile parseShaderFile(std::string_view code, const std::filesystem::path& file, ShaderLanguage language,
                           std::optional<std::string_view> description, const std::filesystem::path& descriptionFile);

// The claim a name states ("reciprocal", "energy-conserving", "isotropic", "delta"), or none.
std::optional<bool Claims::*> claimNamed(std::string_view name);

}  // namespace shadecheck::shaders
