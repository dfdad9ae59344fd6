// Where the shadecheck command finds its companions: the installed layout (<prefix>/bin and
// <prefix>/share/shadecheck) when it runs from an install, else the build and source trees.
#pragma once

#include <filesystem>

namespace shadecheck::runner {

// The folder of the running executable (empty if /proc/self/exe cannot be read).
std::filesystem::path executableDir();

// <prefix>/share/shadecheck/references when installed, else the source tree's references/.
std::filesystem::path defaultReferencesDir();

// shadecheck_scene beside the running executable when installed, else the built one.
std::filesystem::path defaultSceneTool();

}  // namespace shadecheck::runner
