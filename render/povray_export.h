// Writes a scene as equivalent POV-Ray 3.7 SDL (`#version 3.7;` first, assumed_gamma 1.0,
// explicit right and up), for rendering the references with the installed povray.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "render/scene.h"

namespace shadecheck::render {

std::string toPovray(const Scene& scene);

// Through a temporary file and a rename (io/atomic_file.h): an interrupted write leaves the
// previous file whole. Throws FileWriteError naming the file.
void writePovray(const Scene& scene, const std::filesystem::path& file);

// The POV-Ray command that renders `pov` into the half-float EXR `exr` exactly as the references
// were made (povray-3.7-shading.md §5): its arguments, and the same as one shell-quoted line.
std::vector<std::string> povrayArguments(const Scene& scene, const std::filesystem::path& pov,
                                         const std::filesystem::path& exr);
std::string povrayCommand(const Scene& scene, const std::filesystem::path& pov, const std::filesystem::path& exr);

}  // namespace shadecheck::render
