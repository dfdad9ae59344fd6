// The user's shading code as the generated compute shader wraps it: the GLSL, the file it came
// from (named in every message), the parameters it reads as uniforms, and the functions it defines.
#pragma once

#include <cctype>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "io/exit_status.h"
#include "models/parameters.h"

namespace shadecheck::shaders {

// A malformed shader file or description. The message is "file:line: problem" (or names the
// JSON Pointer of a description's value).
class ShaderFileError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// The largest shader file read: the files in the wild are a few KiB.
inline constexpr std::uintmax_t kMaxShaderFileBytes = 1u << 20;

enum class ShaderParameterKind { Float, Color, Bool };

// One declared parameter: a float has its range, a colour is in [0, 1] per channel, a bool is
// a scalar 0 or 1 to the validators and a GLSL bool to the shader.
struct ShaderParameter {
    std::string name;
    ShaderParameterKind kind = ShaderParameterKind::Float;
    double min = 0.0;
    double max = 1.0;
    Rgb<double> defaultValue{0.0};
    std::string description;
    int line = 0;  // where a .brdf file declares it
};

// GLSL text cut from a file, and the line of the file its first line is.
struct GlslSource {
    std::string text;
    int firstLine = 1;
};

// Which functions the shader defines and the generated main calls.
enum class ShaderConvention {
    // BRDF Explorer: vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y).
    BrdfExplorer,
    // shadecheck's plain shader file (examples/glsl/README.md): vec3 eval(vec3 wi, vec3 wo), and
    // optionally float pdf(vec3 wi, vec3 wo) with bool sampleBrdf(vec2 u, vec3 wo, out vec3 wi,
    // out float pdf), in the shading frame (normal +z); float3 and float2 in HLSL.
    Plain,
};

// The shader's own sampler, if it has one: a plain file's pdf and sampleBrdf, or a BRDF Explorer
// file's isFunc block, whose sampleBRDF(u, v, normal, tangent, bitangent, out wi, out pdf) reports
// the density of each direction it draws but has no pdf(wi, wo) (it is not given the viewer
// direction either: it draws from one distribution for every wo). Without one, shadecheck samples
// the cosine-weighted hemisphere.
enum class ShaderSampler { None, PdfAndSample, SamplesOnly };

// The language of the user's code: GLSL 4.50 for Vulkan, or HLSL (glslang's HLSL front end).
enum class ShaderLanguage { Glsl, Hlsl };

struct ShaderProgram {
    std::filesystem::path file;
    std::vector<ShaderParameter> parameters;
    GlslSource source;
    ShaderConvention convention = ShaderConvention::Plain;
    ShaderLanguage language = ShaderLanguage::Glsl;
    ShaderSampler sampler = ShaderSampler::None;
    GlslSource samplerSource;  // the isFunc block of a BRDF Explorer file (SamplesOnly)
};

// A character of a GLSL or HLSL identifier: a letter, a digit or '_'.
inline bool isIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// An identifier a parameter may be named (in GLSL and HLSL): letters, digits and '_', not starting with a digit,
// not reserved to GLSL ("gl_" prefixes, double underscores), not a name the generated shader uses
// itself ("shadecheck" prefixes), at most 64 characters.
bool isShaderIdentifier(std::string_view name);

// Whether `name` appears in `glsl` as a whole word followed by '(' (a definition or a call).
bool definesFunction(std::string_view glsl, std::string_view name);

// The parameters as a model schema (a bool as a scalar in [0, 1]).
std::vector<ParameterSpec> schemaOf(const std::vector<ShaderParameter>& parameters);

}  // namespace shadecheck::shaders
