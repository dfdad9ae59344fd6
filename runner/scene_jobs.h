// `shadecheck render` and `shadecheck compare`: our renderer on a scene, and our render against
// POV-Ray's, through the shadecheck_scene tool (which links OpenImageIO; this command does not).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "runner/outputs.h"

namespace shadecheck::runner {

struct RenderOptions {
    std::filesystem::path scene;   // scene.json
    std::filesystem::path output;  // .exr (linear, half float) or .png (sRGB, 8 bit)
    std::vector<int> size;         // empty: the scene's own resolution; else {width, height}
    std::string integrator = "povray";
    int samples = 256;             // furnace integrator only
    bool distantApproximation = false;
    std::filesystem::path sceneTool;  // empty: the installed or built shadecheck_scene
};

struct CompareOptions {
    std::vector<std::filesystem::path> scenes;  // empty: every reference scene
    std::filesystem::path referenceImage;       // with one scene: compare with this render instead
    std::filesystem::path references;           // empty: the installed or source-tree references/
    std::filesystem::path sceneTool;
    OutputOptions outputs;
};

// Runs the scene tool in place of this process's own work; its exit code (0, 2) is returned.
int runRender(const RenderOptions& options, std::ostream& err);

// One line per scene; exit code as `validate` (0 all pass, 1 one failed, 2 bad input, 3 error).
int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err);

}  // namespace shadecheck::runner
