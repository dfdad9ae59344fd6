// Every reference scene rendered by the `povray` integrator against the committed POV-Ray render:
// every pixel finite and within the scene's tolerance after rounding to half, at most the scene's
// share over. CTest runs these once per instruction set (SHADECHECK_ISA), so Embree's 16-, 8- and
// 4-wide kernels are each checked on any machine that has them.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "models/isa_test_support.h"
#include "render/image_compare.h"
#include "render/image_io.h"
#include "render/renderer.h"
#include "render/reference_scenes.h"
#include "render/scene.h"

namespace shadecheck::render {
namespace {

using testing::referenceSceneNames;

// Pixels of `image` that are NaN or infinite, in any channel.
long nonFinitePixels(const Image& image) {
    long count = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const float* p = image.at(x, y);
            count += !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
        }
    return count;
}

class ReferenceScene : public shadecheck::testing::UnderSelectedIsaWithParam<std::string> {};

TEST_P(ReferenceScene, PovrayIntegratorMatchesPovray) {
    const std::filesystem::path dir = std::filesystem::path(SHADECHECK_REFERENCES_DIR) / GetParam();
    const Scene scene = loadScene(dir / "scene.json");
    const Image ours = renderScene(scene);
    EXPECT_EQ(nonFinitePixels(ours), 0) << "under " << isaName(selectedIsa());
    const Image reference = readImage(dir / "povray.exr");
    ImageComparison c = compareImages(scene.name, ours, reference, scene.thresholds);
    const auto diff = std::filesystem::path(::testing::TempDir()) / ("shadecheck-" + scene.name + "-diff.png");
    c.reproduce = "shadecheck_scene compare " + (dir / "scene.json").string() + " " + (dir / "povray.exr").string() +
                  " --diff " + diff.string();
    writePng(differenceImage(ours, reference, scene.thresholds.absolute), diff);
    std::cout << formatComparison(c) << "  difference image: " << diff.string() << "\n";
    EXPECT_EQ(c.verdict, CompareVerdict::Pass) << formatComparison(c);
}

// Where every object also carries a shadecheck material stating its finish as a BRDF, the direct
// integrator (models/ through L = f·Li·cosθi) must meet the same target against POV-Ray.
std::vector<std::string> scenesWithMaterials() {
    std::vector<std::string> names;
    for (const std::string& name : referenceSceneNames()) {
        try {
            const Scene scene = loadScene(std::filesystem::path(SHADECHECK_REFERENCES_DIR) / name / "scene.json");
            bool all = !scene.objects.empty();
            for (const Object& o : scene.objects) all = all && o.material.has_value();
            if (all) names.push_back(name);
        } catch (const SceneError&) {
            // A broken scene fails PovrayIntegratorMatchesPovray with its message.
        }
    }
    return names;
}

class MaterialReferenceScene : public shadecheck::testing::UnderSelectedIsaWithParam<std::string> {};

TEST_P(MaterialReferenceScene, DirectIntegratorMatchesPovray) {
    const std::filesystem::path dir = std::filesystem::path(SHADECHECK_REFERENCES_DIR) / GetParam();
    const Scene scene = loadScene(dir / "scene.json");
    const Image ours = renderScene(scene, {.integrator = Integrator::Direct});
    EXPECT_EQ(nonFinitePixels(ours), 0) << "under " << isaName(selectedIsa());
    ImageComparison c = compareImages(scene.name, ours, readImage(dir / "povray.exr"), scene.thresholds);
    c.reproduce = "shadecheck_scene compare " + (dir / "scene.json").string() + " " + (dir / "povray.exr").string() +
                  " --integrator direct";
    std::cout << formatComparison(c);
    EXPECT_EQ(c.verdict, CompareVerdict::Pass) << formatComparison(c);
}

INSTANTIATE_TEST_SUITE_P(References, ReferenceScene, ::testing::ValuesIn(referenceSceneNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return "s" + p.param; });

INSTANTIATE_TEST_SUITE_P(References, MaterialReferenceScene, ::testing::ValuesIn(scenesWithMaterials()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return "s" + p.param; });

}  // namespace
}  // namespace shadecheck::render
