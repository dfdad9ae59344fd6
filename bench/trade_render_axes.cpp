// The renderer's trade axes: the povray integrator's path specialised to the scene's features vs
// the general path, each exact or with the lecture's distant light and viewer approximation
// (constant H), on reference scenes: image RMS and max error against the general exact render,
// and the time per pixel of the render alone (the Embree BVH is built once, outside the timing).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "bench/trade.h"
#include "bench/trade_timing.h"
#include "render/ray_tracer.h"
#include "render/renderer.h"
#include "render/scene.h"
#include "render/scene_features.h"

namespace shadecheck::trade {
namespace {

struct ImageError {
    double rms = 0.0, max = 0.0;
    bool finite = true;
};

// Over every channel of every pixel, on the raw float images.
ImageError imageError(const render::Image& image, const render::Image& reference) {
    ImageError e;
    double sumSquares = 0.0;
    for (std::size_t k = 0; k < image.pixels.size(); ++k) {
        double d = std::abs(double(image.pixels[k]) - double(reference.pixels[k]));
        e.finite = e.finite && std::isfinite(image.pixels[k]);
        sumSquares += d * d;
        e.max = std::max(e.max, d);
    }
    e.rms = std::sqrt(sumSquares / static_cast<double>(image.pixels.size()));
    return e;
}

TradeAxis renderAxis(const std::string& axisName, const std::filesystem::path& sceneFile, TradeSize size, int scale) {
    render::Scene scene = render::loadScene(sceneFile);
    scene.width *= scale;
    scene.height *= scale;
    const render::RayTracer tracer(scene);
    const double pixels = double(scene.width) * double(scene.height);
    const int repeats = size == TradeSize::Quick ? 3 : 9;
    char description[256];
    std::snprintf(description, sizeof description,
                  "povray integrator on %s at %dx%d (features: %s): general vs specialised path, exact vs constant H",
                  scene.name.c_str(), scene.width, scene.height, render::describeFeatures(render::sceneFeatures(scene)).c_str());
    TradeAxis axis{axisName, description, "the general path's exact render",
                   "image RMS error over every channel of every pixel (linear radiance)", "ns per pixel", {}};
    const render::Image reference = render::renderScene(scene, tracer, {.specialise = false});
    struct Setting {
        const char* name;
        bool specialise, distant;
    };
    for (Setting s : {Setting{"general", false, false}, Setting{"specialised", true, false},
                      Setting{"general, constant H", false, true}, Setting{"specialised, constant H", true, true}}) {
        const render::RenderOptions options{.specialise = s.specialise, .distantApproximation = s.distant};
        render::Image image;
        Timing t = timeMedian([&] { image = render::renderScene(scene, tracer, options); }, pixels, repeats);
        ImageError e = imageError(image, reference);
        if (!e.finite) throw std::runtime_error("trade: render '" + std::string(s.name) + "' of " + scene.name + " is not finite");
        TradeVariant v;
        v.name = s.name;
        v.error = e.rms;
        v.rmsError = e.rms;
        v.maxError = e.max;
        v.timeNs = t.medianNs;
        v.timeSpread = t.spread;
        v.check = "every pixel finite; the timed render is the one compared";
        axis.variants.push_back(v);
    }
    return axis;
}

}  // namespace

std::vector<TradeAxis> renderAxes(TradeSize size, const std::string& references) {
    const std::filesystem::path root = references;
    for (const char* scene : {"19_mesh_100k", "05_specular_metallic"})
        if (!std::filesystem::exists(root / scene / "scene.json"))
            throw std::invalid_argument(references + ": no reference scene '" + scene + "' (expected " +
                                        (root / scene / "scene.json").string() + ")");
    // Full: twice the scene's size in each direction (the native sizes are thumbnails).
    const int scale = size == TradeSize::Quick ? 1 : 2;
    return {renderAxis("render-path", root / "19_mesh_100k" / "scene.json", size, scale),
            renderAxis("render-path-spheres", root / "05_specular_metallic" / "scene.json", size, scale)};
}

}  // namespace shadecheck::trade
