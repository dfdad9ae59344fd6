// The compute shader that evaluates a user's BRDF over a batch of direction pairs, and its
// compilation to SPIR-V. The user's GLSL is pasted in under #line directives naming the user's
// file, so that every compiler message names the line of that file, not of the generated shader.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "shaders/brdf_explorer_file.h"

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

// GLSL 450 for Vulkan: binding 0 holds the pairs (wi, wo) as 2n vec4, binding 1 receives f as n
// vec4, binding 2 the parameters (parameterLayout), a push constant the count n. The shading
// frame is shadecheck's: N = +z, X = +x, Y = +y; L = wi (toward the light), V = wo.
std::string brdfComputeShader(const BrdfExplorerFile& file);

// SPIR-V for Vulkan 1.1 from GLSL compute-shader source (glslang); `name` is the source's name
// in messages. Throws ShaderCompileError with the compiler's messages.
std::vector<std::uint32_t> compileComputeShader(const std::string& source, const std::string& name);

}  // namespace shadecheck::shaders
