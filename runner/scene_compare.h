// Comparing reference scenes with POV-Ray's renders for `compare` and `report`: each scene is
// rendered and compared by the shadecheck_scene tool in a child process (it links OpenImageIO,
// which the shadecheck command keeps out of its own start-up).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/html_report.h"
#include "validators/result.h"

namespace shadecheck::runner {

struct SceneRun {
    std::string name;
    ValidationResult result;          // validator "povray-reference", model "scene:<name>"
    std::vector<ReportImage> images;  // ours, POV-Ray's and the difference, when the tool wrote them
    // The scene tool refused its input (exit 2: a malformed scene or reference image), with its
    // message; the result is then an ERROR naming it.
    std::optional<std::string> badInput;
};

// A scene and the POV-Ray render to compare ours with.
struct SceneInput {
    std::string name;                     // the scene folder's name
    std::filesystem::path scene;          // scene.json
    std::filesystem::path referenceImage; // POV-Ray's render (povray.exr)
};

// The folders under `root` holding both scene.json and povray.exr, sorted by name.
std::vector<SceneInput> referenceScenes(const std::filesystem::path& root);

// The case key of a scene's comparison ("scene:NAME/povray/povray-reference"), as the report and
// a merge's enumeration name it.
std::string sceneCaseKey(const SceneInput& scene);

// A scene named on the command line: a folder holding scene.json and povray.exr, or a scene.json
// file with povray.exr beside it. nullopt with a message naming the path and what is missing.
std::optional<SceneInput> sceneFromPath(const std::filesystem::path& path, std::string& error);

// Renders the scene with our povray integrator and compares it with the POV-Ray render, keeping
// the images in `work`. A tool that crashes, hangs (5 minutes) or writes no result becomes an
// Error result naming what happened.
SceneRun compareScene(const SceneInput& scene, const std::filesystem::path& tool, const std::filesystem::path& work);

// Every scene, in parallel, results in the order of `scenes`.
std::vector<SceneRun> compareScenes(const std::vector<SceneInput>& scenes, const std::filesystem::path& tool,
                                    const std::filesystem::path& work);

}  // namespace shadecheck::runner
