#include "runner/scene_jobs.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <iostream>
#include <ostream>

#include "io/atomic_file.h"
#include "io/read_file.h"
#include "plugin/isolated_process.h"
#include "runner/install_layout.h"
#include "runner/scene_compare.h"

namespace shadecheck::runner {
namespace {

namespace fs = std::filesystem;

fs::path sceneTool(const fs::path& option) { return option.empty() ? defaultSceneTool() : option; }

// Empty when `file` is a regular file, else why it is not ("PATH: it is a FIFO, not a regular file").
std::string whyNotReadable(const fs::path& file) {
    try {
        regularFileSize(file);
        return {};
    } catch (const InputFileError& e) {
        return e.what();
    }
}

}  // namespace

int runRender(const RenderOptions& options, std::ostream& err) {
    if (const std::string why = whyNotReadable(options.scene); !why.empty()) {
        err << "shadecheck render: scene: " << why << "\n";
        return 2;
    }
    std::vector<std::string> args{sceneTool(options.sceneTool).string(), "render", options.scene.string(),
                                  options.output.string(), "--integrator", options.integrator, "--samples",
                                  std::to_string(options.samples)};
    if (!options.size.empty()) {
        args.insert(args.end(), {"--size", std::to_string(options.size[0]), std::to_string(options.size[1])});
    }
    if (options.distantApproximation) args.push_back("--distant-approximation");
    // The tool does the work with this process's standard streams; its exit code is ours.
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::cout.flush();
    ::execv(argv[0], argv.data());
    err << "shadecheck render: cannot run the scene tool '" << args[0] << "': " << std::strerror(errno) << "\n";
    return 3;
}

int runCompare(const CompareOptions& options, std::ostream& out, std::ostream& err) {
    std::vector<SceneInput> scenes;
    if (options.scenes.empty()) {
        const fs::path root = options.references.empty() ? defaultReferencesDir() : options.references;
        scenes = referenceScenes(root);
        if (scenes.empty()) {
            err << "shadecheck compare: '" << root.string() << "' holds no reference scene (folders with scene.json and povray.exr)\n";
            return 2;
        }
    } else if (!options.referenceImage.empty()) {
        if (options.scenes.size() != 1) {
            err << "shadecheck compare: --reference-image needs exactly one scene, not " << options.scenes.size() << "\n";
            return 2;
        }
        const fs::path& path = options.scenes.front();
        const fs::path scene = fs::is_directory(path) ? path / "scene.json" : path;
        for (const auto& [what, file] : {std::pair{"scene", scene}, std::pair{"reference image", options.referenceImage}}) {
            if (const std::string why = whyNotReadable(file); !why.empty()) {
                err << "shadecheck compare: " << what << ": " << why << "\n";
                return 2;
            }
        }
        scenes.push_back({fs::absolute(scene).parent_path().filename().string(), scene, options.referenceImage});
    } else {
        for (const fs::path& path : options.scenes) {
            std::string error;
            std::optional<SceneInput> scene = sceneFromPath(path, error);
            if (!scene) {
                err << "shadecheck compare: " << error << "\n";
                return 2;
            }
            scenes.push_back(*scene);
        }
    }

    std::vector<fs::path> inputs{options.references.empty() ? defaultReferencesDir() : options.references};
    for (const SceneInput& s : scenes) inputs.insert(inputs.end(), {s.scene, s.referenceImage});
    if (auto refused = refusedOutputs(options.outputs, inputs, err, "shadecheck compare")) return *refused;

    const auto start = std::chrono::steady_clock::now();
    const fs::path work = fs::temp_directory_path() / ("shadecheck-compare-" + std::to_string(::getpid()));
    std::vector<ValidationResult> results;
    std::vector<ReportImage> images;
    std::vector<SceneRun> runs = compareScenes(scenes, sceneTool(options.sceneTool), work);
    // A scene or reference image the user named that the scene tool cannot use (malformed, a
    // truncated image, channels other than R, G, B, another size) is bad input: exit 2 with the
    // tool's message, nothing written. In the references folder it stays an ERROR of the run.
    const auto refused = std::find_if(runs.begin(), runs.end(), [](const SceneRun& run) { return run.badInput.has_value(); });
    if (!options.scenes.empty() && refused != runs.end()) {
        std::error_code ignored;
        fs::remove_all(work, ignored);
        err << "shadecheck compare: " << *refused->badInput;
        if (!refused->badInput->empty() && refused->badInput->back() != '\n') err << "\n";
        return 2;
    }
    for (auto& run : runs) {
        out << summaryLine(run.result) << "\n    reproduce: " << run.result.reproduce << "\n";
        if (!run.result.message.empty() && run.result.verdict != Verdict::Pass) out << "    " << run.result.message << "\n";
        results.push_back(std::move(run.result));
        images.insert(images.end(), run.images.begin(), run.images.end());
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto unwritten = exitCodeIfItThrows(
        "shadecheck compare", err, [&] { writeOutputs(makeReport(results, Tier::Quick, 0, Shard{}, wall), options.outputs, images); });
    const int status = unwritten.value_or(exitCodeFor(results));
    std::error_code ignored;
    fs::remove_all(work, ignored);
    return status;
}

}  // namespace shadecheck::runner
