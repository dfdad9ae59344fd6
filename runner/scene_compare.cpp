#include "runner/scene_compare.h"

#include <algorithm>
#include <chrono>
#include <fstream>

#include <tbb/parallel_for.h>

#include "io/child_process.h"
#include "io/command_line.h"
#include "report/json_report.h"

namespace shadecheck::runner {
namespace {

namespace fs = std::filesystem;

// A scene's comparison is named by its folder, whatever its scene.json calls it.
void nameAfter(const SceneInput& scene, ValidationResult& r) {
    r.validator = "povray-reference";
    r.model = "scene:" + scene.name;
    r.preset = "povray";
}

ValidationResult sceneError(const SceneInput& scene, const std::string& message) {
    ValidationResult r;
    nameAfter(scene, r);
    r.verdict = Verdict::Error;
    r.message = message;
    r.reproduce =
        CommandLine("shadecheck").arg("compare").arg(scene.scene.string()).option("--reference-image", scene.referenceImage.string()).text();
    return r;
}

}  // namespace

std::string sceneCaseKey(const SceneInput& scene) {
    ValidationResult r;
    nameAfter(scene, r);
    return caseKey(r);
}

std::vector<SceneInput> referenceScenes(const fs::path& root) {
    std::vector<SceneInput> scenes;
    if (!fs::is_directory(root)) return scenes;
    for (const auto& e : fs::directory_iterator(root))
        if (fs::exists(e.path() / "scene.json") && fs::exists(e.path() / "povray.exr"))
            scenes.push_back({e.path().filename().string(), e.path() / "scene.json", e.path() / "povray.exr"});
    std::sort(scenes.begin(), scenes.end(), [](const SceneInput& a, const SceneInput& b) { return a.name < b.name; });
    return scenes;
}

std::optional<SceneInput> sceneFromPath(const fs::path& path, std::string& error) {
    const fs::path scene = fs::is_directory(path) ? path / "scene.json" : path;
    if (!fs::is_regular_file(scene)) {
        error = "scene '" + path.string() + "': no such folder or file (expected a scene folder or its scene.json)";
        return std::nullopt;
    }
    const fs::path folder = scene.parent_path().empty() ? fs::path(".") : scene.parent_path();
    const fs::path reference = folder / "povray.exr";
    if (!fs::is_regular_file(reference)) {
        error = "scene '" + scene.string() + "': no POV-Ray render beside it ('" + reference.string() +
                "' is missing; give one with --reference-image)";
        return std::nullopt;
    }
    return SceneInput{fs::absolute(folder).filename().string(), scene, reference};
}

SceneRun compareScene(const SceneInput& scene, const fs::path& tool, const fs::path& work) {
    SceneRun run;
    run.name = scene.name;
    fs::path images = work / ("images-" + run.name), result = work / (run.name + ".json");
    const ChildExit child = runChild({.argv = {tool.string(), "compare", scene.scene.string(), scene.referenceImage.string(),
                                               "--images", images.string(), "--result", result.string()},
                                      .timeout = std::chrono::minutes(5)});
    if (!fs::exists(result)) {
        run.result = sceneError(scene, "the scene tool " + child.describe() + ": " + child.errorOutput);
        if (child.kind == ChildExit::Kind::Exited && child.exitCode == 2) run.badInput = child.errorOutput;
        return run;
    }
    std::ifstream in(result);
    std::string line;
    std::getline(in, line);
    run.result = parseResultJsonLine(line, result.string());
    nameAfter(scene, run.result);
    for (const char* kind : {"ours", "povray", "difference"}) {
        fs::path unique = work / (run.name + "-" + kind + ".png");
        std::error_code ignored;
        fs::rename(images / (std::string(kind) + ".png"), unique, ignored);
        if (fs::exists(unique))
            run.images.push_back({run.name, std::string(kind) == "povray" ? "POV-Ray 3.7" : kind, unique});
    }
    return run;
}

std::vector<SceneRun> compareScenes(const std::vector<SceneInput>& scenes, const fs::path& tool, const fs::path& work) {
    fs::create_directories(work);
    std::vector<SceneRun> runs(scenes.size());
    tbb::parallel_for(std::size_t(0), scenes.size(), [&](std::size_t i) { runs[i] = compareScene(scenes[i], tool, work); });
    return runs;
}

}  // namespace shadecheck::runner
