// User functions named like GLSL built-ins. Desktop GLSL, which BRDF Explorer files are written
// in, lets a user's function of a built-in's name hide the built-in (GLSL 1.20 §6.1: "a
// user-defined function of the same name hides all built-in functions of that name"); glslang's
// Vulkan GLSL 4.50 refuses the definition. Renaming the user's definitions and every call of that
// name in the user's code keeps the desktop meaning: a hand-written reflect() with the opposite
// sign stays the one called.
#pragma once

#include <set>
#include <string>
#include <string_view>

namespace shadecheck::shaders {

// The prefix a renamed function gets: "reflect" becomes "shadecheckUser_reflect".
inline constexpr std::string_view kRenamedBuiltinPrefix = "shadecheckUser_";

struct RenamedGlsl {
    std::string text;            // the same lines, the user's built-in names renamed
    std::set<std::string> names;  // the built-in names the user defines
};

// `glsl` with every function it defines under a GLSL built-in's name renamed, at its definition
// (or prototype) and at each call; comments are left as they are.
RenamedGlsl renameUserBuiltins(std::string_view glsl);

}  // namespace shadecheck::shaders
