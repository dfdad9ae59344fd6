// BRDF Explorer's analytic .brdf files (Disney's BRDF Explorer): the parameters a file declares
// and the GLSL that defines BRDF(L, V, N, X, Y), each with the file's line numbers, so that a
// compiler error names the line of the user's file and not of the generated shader.
//
// The format, as read here:
//   - the first line that is not blank or a '#' comment is "analytic";
//   - between blocks, only blank and '#' comment lines;
//   - "::begin parameters" ... "::end parameters": lines "float NAME MIN MAX DEFAULT",
//     "color NAME R G B" (each in [0, 1]) and "bool NAME DEFAULT" (0, 1, true or false), and
//     blank or '#' comment lines;
//   - "::begin shader" ... "::end shader" (required, once): GLSL defining
//     vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y), which sees each parameter by its name;
//   - "::begin isFunc" ... "::end isFunc" (optional): GLSL defining
//     vec3 sampleBRDF(float u, float v, vec3 normal, vec3 tangent, vec3 bitangent,
//                     out vec3 wi, out float pdf).
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "shaders/shader_source.h"

namespace shadecheck::shaders {

struct BrdfExplorerFile {
    std::filesystem::path file;
    std::vector<ShaderParameter> parameters;
    GlslSource shader;                   // defines BRDF(L, V, N, X, Y)
    std::optional<GlslSource> sampler;   // defines sampleBRDF(...), from ::begin isFunc
};

// Reads and parses `file`. Throws ShaderFileError naming the file and line (or the reason the
// file cannot be read: missing, not a regular file, larger than kMaxShaderFileBytes).
BrdfExplorerFile readBrdfExplorerFile(const std::filesystem::path& file);

// Parses the text of a .brdf file; `file` names it in messages.
BrdfExplorerFile parseBrdfExplorer(std::string_view text, const std::filesystem::path& file);

// The file's shader, and its isFunc sampler if it has one, as the generated compute shader wraps them.
ShaderProgram programOf(const BrdfExplorerFile& file);

}  // namespace shadecheck::shaders
