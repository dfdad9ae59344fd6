// shadecheck_scene: export a scene to POV-Ray SDL, render it, or compare a render with a reference.
//
//   shadecheck_scene export  <scene.json> <out.pov>
//   shadecheck_scene povray-command <scene.json> <in.pov> <out.exr>
//   shadecheck_scene render  <scene.json> <out.exr|out.png> [--size W H] [--integrator I] [--samples N]
//   shadecheck_scene compare <scene.json> <reference.exr> [--diff difference.png] [--integrator I]
//                            [--images DIR] [--result FILE] [--distant-approximation]
//
// --images writes ours.png, povray.png and difference.png into DIR (for the HTML report);
// --result writes the comparison as one result record in the report's JSON form.
// --distant-approximation (render, compare) uses the lecture's constant half vector H.
//
// I is povray (default), direct or furnace. It is a separate tool, not a `shadecheck` subcommand,
// because OpenImageIO adds about 0.7 s of start-up to every process that links it.
// Exit codes: 0 success (compare: pass), 1 compare failed, 2 bad input or usage.

#include <charconv>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "render/furnace_integrator.h"
#include "render/image_compare.h"
#include "render/image_io.h"
#include "render/povray_export.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "io/atomic_file.h"
#include "io/command_line.h"
#include "io/exit_status.h"
#include "report/json_report.h"

namespace {

int usage() {
    std::cerr << "usage: shadecheck_scene export <scene.json> <out.pov>\n"
                 "       shadecheck_scene povray-command <scene.json> <in.pov> <out.exr>\n"
                 "       shadecheck_scene render <scene.json> <out.exr|out.png> [--size W H] [--integrator I] [--samples N]\n"
                 "       shadecheck_scene compare <scene.json> <reference.exr> [--diff out.png] [--integrator I]\n"
                 "                                [--images DIR] [--result FILE] [--distant-approximation]\n"
                 "I: povray (default), direct or furnace\n";
    return 2;
}

struct ToolOptions {
    std::string integrator = "povray";
    int width = 0, height = 0, samples = 256;
    std::string difference;
    std::string imagesDir;
    std::string resultFile;
    bool distantApproximation = false;
};

// The comparison as a validator-shaped result record, so the report and the gate treat
// reference scenes and validators alike.
shadecheck::ValidationResult toResult(const shadecheck::render::ImageComparison& c, const std::string& integrator) {
    using namespace shadecheck;
    ValidationResult r;
    r.validator = "povray-reference";
    r.model = "scene:" + c.name;
    r.preset = integrator;
    r.claimed = true;
    r.holds = c.verdict == render::CompareVerdict::Pass;
    r.verdict = c.verdict == render::CompareVerdict::Error ? Verdict::Error : verdictFor(true, r.holds);
    r.figureName = c.figureName;
    r.figure = c.figure;
    r.threshold = c.threshold;
    r.thresholdText = c.thresholdText;
    r.samples = c.pixelCount;
    r.tier = "quick";
    r.reproduce = c.reproduce;
    r.message = c.message;
    if (!c.worst.empty()) {
        const auto& w = c.worst.front();
        r.worst.what = "pixel (" + std::to_string(w.x) + ", " + std::to_string(w.y) + "): ours " + std::to_string(w.ours[0]) +
                       ", " + std::to_string(w.ours[1]) + ", " + std::to_string(w.ours[2]) + " vs POV-Ray " +
                       std::to_string(w.reference[0]) + ", " + std::to_string(w.reference[1]) + ", " +
                       std::to_string(w.reference[2]);
    }
    r.measures = {{"max error", c.maxError}, {"mean error", c.meanError}, {"RMS error", c.rmsError},
                  {"PSNR (dB)", c.psnr}, {"pixels over the tolerance", static_cast<double>(c.pixelsOver)}};
    return r;
}

// Bad command-line arguments: the message names the option and the value.
class UsageError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// The largest --samples: 2^20 samples per pixel already takes hours at the largest image.
constexpr int kMaxSamplesPerPixel = 1 << 20;

int integerOption(const std::string& option, const std::string& text, int lo, int hi) {
    int value = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value < lo || value > hi)
        throw UsageError(option + ": '" + text + "' is not an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
    return value;
}

// Parses the options after the two positional arguments; throws UsageError.
void parseOptions(const std::vector<std::string>& args, std::size_t first, ToolOptions& o) {
    using shadecheck::render::kMaxImageSide;
    for (std::size_t k = first; k < args.size(); ++k) {
        const std::string& a = args[k];
        const std::size_t left = args.size() - k - 1;
        if (a == "--size" && left >= 2) {
            o.width = integerOption("--size (width)", args[++k], 1, kMaxImageSide);
            o.height = integerOption("--size (height)", args[++k], 1, kMaxImageSide);
        } else if (a == "--integrator" && left >= 1) {
            o.integrator = args[++k];
            if (o.integrator != "povray" && o.integrator != "direct" && o.integrator != "furnace")
                throw UsageError("--integrator: unknown integrator '" + o.integrator + "' (povray, direct, furnace)");
        } else if (a == "--samples" && left >= 1) {
            o.samples = integerOption("--samples", args[++k], 1, kMaxSamplesPerPixel);
        } else if (a == "--diff" && left >= 1) {
            o.difference = args[++k];
        } else if (a == "--distant-approximation") {
            o.distantApproximation = true;
        } else if (a == "--images" && left >= 1) {
            o.imagesDir = args[++k];
        } else if (a == "--result" && left >= 1) {
            o.resultFile = args[++k];
        } else if (a.starts_with("--") && (a == "--size" || a == "--integrator" || a == "--samples" || a == "--diff" ||
                                           a == "--images" || a == "--result")) {
            throw UsageError(a + ": expects " + (a == "--size" ? "two values (W H)" : "a value"));
        } else {
            throw UsageError("unexpected argument '" + a + "'");
        }
    }
}

// True for the committed files of a reference scene (a folder holding scene.json and POV-Ray's
// render of it, povray.exr): only scripts/regenerate-references replaces them, by its own
// temporary names. A folder of the user's that holds a scene.json alone is not a reference.
bool isReferenceFile(const std::filesystem::path& file) {
    const std::string name = file.filename().string();
    if (name != "povray.exr" && name != "scene.pov" && name != "scene.json") return false;
    const std::filesystem::path dir = file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path();
    return std::filesystem::exists(dir / "scene.json") && std::filesystem::exists(dir / "povray.exr");
}

// An image output is .exr (linear float) or .png (sRGB, 8 bits): the format follows the name.
void requireImageName(const std::filesystem::path& file, const char* what) {
    const std::string ext = file.extension().string();
    if (ext != ".exr" && ext != ".png")
        throw UsageError(std::string(what) + " '" + file.string() + "': " +
                         (ext.empty() ? std::string("the name has no extension") : "'" + ext + "' is not an image type") +
                         "; name it .exr (linear) or .png (sRGB)");
}

void refuseReferenceOutput(const std::filesystem::path& file) {
    if (isReferenceFile(file))
        throw UsageError("refusing to overwrite the reference file '" + file.string() +
                         "' (only scripts/regenerate-references writes references)");
}

// Before any work: an output may not be a reference, one of this run's inputs, or anything but a
// regular file (io/atomic_file.h's OutputRefused, exit 2).
void refuseOutput(const std::filesystem::path& file, const std::vector<std::filesystem::path>& inputs) {
    refuseReferenceOutput(file);
    shadecheck::checkReplaceable(file, shadecheck::Replaced::File);
    shadecheck::checkNotAnInput(file, inputs);
}

// An image replaced atomically (io/atomic_file.h): an interrupted run leaves the previous image
// whole. `write` writes the image to the path it is given, choosing the format by its extension.
template <typename Write>
void writeImageAtomically(const std::filesystem::path& file, Write&& write) {
    refuseReferenceOutput(file);
    shadecheck::replaceAtomically(file, shadecheck::Replaced::File, write);
}

shadecheck::render::Image renderWith(shadecheck::render::Scene scene, const ToolOptions& o) {
    using namespace shadecheck::render;
    if (o.width > 0) scene.width = o.width;
    if (o.height > 0) scene.height = o.height;
    if (o.integrator == "furnace") return renderFurnace(scene, {.samplesPerPixel = o.samples}).mean;
    return renderScene(scene, {.integrator = o.integrator == "direct" ? Integrator::Direct : Integrator::Povray,
                               .distantApproximation = o.distantApproximation});
}

}  // namespace

int main(int argc, char** argv) {
    using namespace shadecheck::render;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() < 3) return usage();
    try {
        const Scene scene = loadScene(args[1]);
        const std::string& command = args[0];
        ToolOptions options;
        if (command == "export" && args.size() == 3) {
            refuseReferenceOutput(args[2]);
            writePovray(scene, args[2]);
            return 0;
        }
        if (command == "povray-command" && args.size() == 4) {
            std::cout << povrayCommand(scene, args[2], args[3]) << "\n";
            return 0;
        }
        if (command == "render") {
            parseOptions(args, 3, options);
            if (!options.difference.empty()) throw UsageError("--diff: only for compare");
            refuseOutput(args[2], {args[1]});
            requireImageName(args[2], "output");
            const auto start = std::chrono::steady_clock::now();
            const Image image = renderWith(scene, options);
            const auto rendered = std::chrono::steady_clock::now();
            writeImageAtomically(args[2], [&](const std::filesystem::path& to) {
                if (args[2].ends_with(".png")) writePng(image, to);
                else writeExr(image, to, ExrPrecision::Float);
            });
            const auto written = std::chrono::steady_clock::now();
            std::cerr << "render " << std::chrono::duration<double>(rendered - start).count() << " s, write "
                      << std::chrono::duration<double>(written - rendered).count() << " s\n";
            return 0;
        }
        if (command == "compare") {
            parseOptions(args, 3, options);
            if (options.width != 0) throw UsageError("--size: only for render");
            const std::vector<std::filesystem::path> inputs{args[1], args[2]};
            if (!options.difference.empty()) {
                refuseOutput(options.difference, inputs);
                if (std::filesystem::path(options.difference).extension() != ".png")
                    throw UsageError("--diff '" + options.difference +
                                     "': the difference image is written as .png (sRGB); name it .png");
            }
            if (!options.resultFile.empty()) refuseOutput(options.resultFile, inputs);
            if (!options.imagesDir.empty() && std::filesystem::exists(options.imagesDir))  // else made below
                for (const char* name : {"ours.png", "povray.png", "difference.png"})
                    refuseOutput(std::filesystem::path(options.imagesDir) / name, inputs);
            Image reference;
            try {
                reference = readImage(args[2]);
            } catch (const std::exception& e) {
                throw UsageError(std::string("reference image: ") + e.what());
            }
            // A reference of another size has no pixel to compare: bad input, not a failed comparison.
            if (reference.width != scene.width || reference.height != scene.height)
                throw UsageError("reference image: " + args[2] + " is " + std::to_string(reference.width) + " x " +
                                 std::to_string(reference.height) + ", the scene (" + args[1] + ", /image) renders " +
                                 std::to_string(scene.width) + " x " + std::to_string(scene.height));
            const Image ours = renderWith(scene, options);
            ImageComparison c = compareImages(scene.name, ours, reference, scene.thresholds);
            c.reproduce = shadecheck::CommandLine("shadecheck_scene")
                              .arg("compare")
                              .arg(args[1])
                              .arg(args[2])
                              .option("--integrator", options.integrator)
                              .text();
            std::cout << formatComparison(c);
            auto png = [](const Image& image) {
                return [&image](const std::filesystem::path& to) { writePng(image, to); };
            };
            const Image difference = differenceImage(ours, reference, scene.thresholds.absolute);
            if (!options.difference.empty()) writeImageAtomically(options.difference, png(difference));
            if (!options.imagesDir.empty()) {
                std::filesystem::create_directories(options.imagesDir);
                const std::filesystem::path dir = options.imagesDir;
                writeImageAtomically(dir / "ours.png", png(ours));
                writeImageAtomically(dir / "povray.png", png(reference));
                writeImageAtomically(dir / "difference.png", png(difference));
            }
            if (!options.resultFile.empty())
                shadecheck::writeFileAtomically(options.resultFile, shadecheck::resultToJsonLine(toResult(c, options.integrator)) + "\n");
            return c.verdict == CompareVerdict::Pass ? 0 : 1;
        }
        return usage();
    } catch (...) {
        return shadecheck::reportFailure("shadecheck_scene", std::cerr);
    }
}
