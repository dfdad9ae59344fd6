// The compute shader that evaluates a user's BRDF over a batch of direction pairs, and its
// compilation to SPIR-V. The user's GLSL is pasted in under #line directives naming the user's
// file, so that every compiler message names the line of that file, not of the generated shader.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "shaders/shader_source.h"

namespace shadecheck::shaders {

// The user's shader does not compile. The message holds the compiler's, which name the user's
// file and line ("ERROR: my.brdf:14: 'foo' : undeclared identifier").
class ShaderCompileError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// Where each parameter lies in the std140 uniform block the shader reads (bytes), and the
// block's size: a float or bool takes 4 bytes at a multiple of 4, a vec3 12 at a multiple of 16.
struct ParameterLayout {
    std::vector<std::uint32_t> offsets;  // one per parameter, in declaration order
    std::uint32_t size = 16;
};
ParameterLayout parameterLayout(const std::vector<ShaderParameter>& parameters);

// Work-group width of the generated shader (invocations per group).
inline constexpr std::uint32_t kWorkGroupSize = 64;

// What one dispatch computes (a push constant selects it). Every item is two vec4 in and two out:
//   Eval:   in (wi, 0), (wo, 0)          out (f, 0), 0
//   Pdf:    in (wi, 0), (wo, 0)          out (pdf, 0, 0, 0), 0
//   Sample: in (u1, u2, 0, 0), (wo, 0)   out (wi, 1 if drawn else 0), (f(wi, wo), pdf)
// Pdf and Sample exist only for a program with a sampler.
enum class ShaderEntry : std::uint32_t { Eval = 0, Pdf = 1, Sample = 2 };

// GLSL 450 for Vulkan, or HLSL for the HLSL program: binding 0 holds the inputs (2n vec4), binding 1 receives the outputs (2n
// vec4), binding 2 the parameters (parameterLayout), push constants the count n and the entry.
// The shading frame is shadecheck's: N = +z, X = +x, Y = +y; L = wi (toward the light), V = wo.
std::string computeShader(const ShaderProgram& program);

// SPIR-V for Vulkan 1.1 from compute-shader source in `language` (glslang; HLSL's entry point is
// main); `name` is the source's name in messages. Throws ShaderCompileError with the compiler's
// messages.
std::vector<std::uint32_t> compileComputeShader(const std::string& source, const std::string& name,
                                                ShaderLanguage language = ShaderLanguage::Glsl);

// The name the generated main's lines carry in compiler messages (#line).
inline constexpr const char* kGeneratedMainName = "shadecheck-generated-main";

// The program's compute shader compiled: compileComputeShader(computeShader(program), ...), with
// an error in the generated main (a call the file's functions do not match: a wrong signature)
// explained by the signatures the convention expects.
std::vector<std::uint32_t> compileProgram(const ShaderProgram& program);

}  // namespace shadecheck::shaders
