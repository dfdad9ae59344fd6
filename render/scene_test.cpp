#include "render/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

namespace shadecheck::render {
namespace {

const char* kMinimal = R"({
  "image": {"width": 160, "height": 90},
  "camera": {"location": [0, 1, -5], "look_at": [0, 1, 0]},
  "lights": [{"position": [1, 5, -3]}],
  "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1, "pigment": [1, 0.5, 0.25],
               "finish": {"phong": 0.5}}]
})";

Scene parse(const std::string& text) { return parseScene(text, "bad.json", SHADECHECK_REFERENCES_DIR); }

// Replaces the first occurrence of `from` in the minimal scene.
std::string edited(const std::string& from, const std::string& to) {
    std::string text = kMinimal;
    auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SceneParse, MinimalSceneHasPovrayDefaultsAndSquarePixelRight) {
    Scene s = parse(kMinimal);
    EXPECT_EQ(s.width, 160);
    ASSERT_EQ(s.objects.size(), 1u);
    const Finish& f = s.objects[0].finish;
    EXPECT_EQ(f.ambient.r, 0.1);  // POV-Ray's defaults (povray-3.7-shading.md §2.5)
    EXPECT_EQ(f.diffuse, 0.6);
    EXPECT_EQ(f.phongSize, 40.0);
    EXPECT_EQ(f.roughness, 0.05);
    EXPECT_EQ(s.global.maxTraceLevel, 5);
    EXPECT_EQ(s.global.adcBailout, 1.0 / 255.0);
    EXPECT_EQ(s.camera.right.x, 160.0 / 90.0);  // width/height, not POV-Ray's 1.33
    EXPECT_EQ(s.lights[0].color.g, 1.0);
}

TEST(SceneParse, UnknownKeyNamesFilePathAndKey) {
    std::string e = errorOf(edited("\"phong\": 0.5", "\"phong\": 0.5, \"phongg\": 1"));
    EXPECT_NE(e.find("bad.json: /objects/0/finish/phongg: unknown key 'phongg'"), std::string::npos) << e;
}

TEST(SceneParse, WrongTypeNamesPath) {
    std::string e = errorOf(edited("\"phong\": 0.5", "\"phong\": \"high\""));
    EXPECT_NE(e.find("bad.json: /objects/0/finish/phong: expected a number, got \"high\""), std::string::npos) << e;
}

TEST(SceneParse, OutOfRangeNamesValueAndRange) {
    std::string e = errorOf(edited("\"lights\"", "\"global_settings\": {\"max_trace_level\": 0}, \"lights\""));
    EXPECT_NE(e.find("/global_settings/max_trace_level: value 0 out of range [1, 256]"), std::string::npos) << e;
    e = errorOf(edited("\"radius\": 1", "\"radius\": -2"));
    EXPECT_NE(e.find("/objects/0/radius: value -2 out of range (0, 1e+06]"), std::string::npos) << e;
}

TEST(SceneParse, ColourChannelOutOfRange) {
    std::string e = errorOf(edited("[1, 0.5, 0.25]", "[1, -0.5, 0.25]"));
    EXPECT_NE(e.find("/objects/0/pigment/1: value -0.5 out of range"), std::string::npos) << e;
}

TEST(SceneParse, MissingMeshFileNamesThePath) {
    std::string e = errorOf(edited("\"type\": \"sphere\", \"center\": [0, 1, 0], \"radius\": 1",
                                   "\"type\": \"mesh\", \"file\": \"no-such.obj\""));
    EXPECT_NE(e.find("bad.json: /objects/0/file: mesh file"), std::string::npos) << e;
    EXPECT_NE(e.find("no-such.obj' does not exist"), std::string::npos) << e;
}

TEST(SceneParse, MissingRequiredKey) {
    std::string e = errorOf(edited("\"radius\": 1, ", ""));
    EXPECT_NE(e.find("/objects/0: missing required key 'radius'"), std::string::npos) << e;
}

TEST(SceneParse, KeyOfAnotherShapeIsUnknown) {
    std::string e = errorOf(edited("\"radius\": 1", "\"radius\": 1, \"normal\": [0, 1, 0]"));
    EXPECT_NE(e.find("/objects/0/normal: unknown key 'normal' for a sphere"), std::string::npos) << e;
}

TEST(SceneParse, InvalidJsonNamesTheFile) {
    std::string e = errorOf("{\"image\": ");
    EXPECT_EQ(e.rfind("bad.json: not valid JSON", 0), 0u) << e;
}

TEST(SceneParse, UnknownMaterialModelAndParameter) {
    std::string e = errorOf(edited("\"finish\"", "\"material\": {\"model\": \"no-such-model\"}, \"finish\""));
    EXPECT_NE(e.find("/objects/0/material/model: unknown model 'no-such-model'"), std::string::npos) << e;
    e = errorOf(edited("\"finish\"", "\"material\": {\"model\": \"lambert\", \"parameters\": {\"zz\": 1}}, \"finish\""));
    EXPECT_NE(e.find("/objects/0/material/parameters/zz: unknown parameter 'zz'"), std::string::npos) << e;
}

TEST(SceneParse, MaterialParametersStartFromDefaults) {
    Scene s = parse(edited("\"finish\"", "\"material\": {\"model\": \"lambert\"}, \"finish\""));
    ASSERT_TRUE(s.objects[0].material.has_value());
    EXPECT_EQ(s.objects[0].material->model, "lambert");
    EXPECT_FALSE(s.objects[0].material->parameters.entries().empty());
}

TEST(SceneParse, SpotKeysOnAPointLightAreRejected) {
    std::string e = errorOf(edited("{\"position\": [1, 5, -3]}", "{\"position\": [1, 5, -3], \"radius\": 10}"));
    EXPECT_NE(e.find("/lights/0/radius: 'radius' applies only to parallel and spot lights"), std::string::npos) << e;
}

// POV-Ray's albedo forms (§2.5): diffuse albedo k stores k(b+1)/2, phong albedo k(s+1)/2, specular
// albedo k(r+2)/(4(2 − 2^(−r/2))) with r = 1/roughness.
TEST(SceneParse, AlbedoFormsAreResolved) {
    Scene s = parse(edited("\"phong\": 0.5",
                           "\"brilliance\": 3, \"diffuse_albedo\": 0.5, \"phong_size\": 9, \"phong_albedo\": 0.2, "
                           "\"roughness\": 0.5, \"specular_albedo\": 1"));
    const Finish& f = s.objects[0].finish;
    EXPECT_DOUBLE_EQ(f.diffuse, 1.0);
    EXPECT_DOUBLE_EQ(f.phong, 1.0);
    EXPECT_DOUBLE_EQ(f.specular, 4.0 / (4.0 * 1.5));
}

TEST(SceneParse, FresnelWithOneColourSetsMinToZero) {
    Scene s = parse(edited("\"phong\": 0.5", "\"reflection\": {\"color\": 0.8, \"fresnel\": true}"));
    EXPECT_EQ(s.objects[0].finish.reflection.min.r, 0.0);
    EXPECT_EQ(s.objects[0].finish.reflection.max.r, 0.8);
    s = parse(edited("\"phong\": 0.5", "\"reflection\": 0.3"));
    EXPECT_EQ(s.objects[0].finish.reflection.min.g, 0.3);
    EXPECT_EQ(s.objects[0].finish.reflection.max.g, 0.3);
}

TEST(SceneParse, PlaneNormalIsNormalised) {
    Scene s = parse(edited("\"type\": \"sphere\", \"center\": [0, 1, 0], \"radius\": 1",
                           "\"type\": \"plane\", \"normal\": [0, 2, 0], \"distance\": 0.5"));
    EXPECT_EQ(s.objects[0].normal.y, 1.0);
    EXPECT_EQ(s.objects[0].distance, 0.5);  // along the normalised normal (§2.1)
}

TEST(SceneParse, CubeSphereGeneratorCountsTriangles) {
    Scene s = parse(edited("\"type\": \"sphere\", \"center\": [0, 1, 0], \"radius\": 1",
                           "\"type\": \"mesh\", \"smooth\": true, \"generator\": {\"type\": \"cube_sphere\", "
                           "\"radius\": 2, \"subdivisions\": 3}"));
    const Mesh& m = *s.objects[0].mesh;
    EXPECT_EQ(m.triangleCount(), 12u * 3u * 3u);
    EXPECT_EQ(m.vertices.size(), 6u * 4u * 4u);
    for (const auto& v : m.vertices) EXPECT_NEAR(length(vecCast<double>(v)), 2.0, 2.0 * 6e-8);  // float rounding
}

// Mesh file errors carry the scene path and the mesh file's own line.
TEST(SceneParse, BadObjIndexNamesSceneMeshFileAndLine) {
    const auto dir = std::filesystem::path(::testing::TempDir()) / "shadecheck-scene-test";
    std::filesystem::create_directories(dir);
    {
        std::ofstream obj(dir / "bad.obj");
        obj << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
    }
    std::string e;
    try {
        parseScene(R"({"image": {"width": 2, "height": 2}, "camera": {},
                       "objects": [{"type": "mesh", "file": "bad.obj"}]})", "bad.json", dir);
    } catch (const SceneError& error) {
        e = error.what();
    }
    EXPECT_NE(e.find("bad.json: /objects/0/file: "), std::string::npos) << e;
    EXPECT_NE(e.find("bad.obj:4: vertex index 9 out of range"), std::string::npos) << e;
    std::filesystem::remove_all(dir);
}

TEST(SceneLoad, EveryReferenceSceneLoads) {
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(SHADECHECK_REFERENCES_DIR)) {
        if (!std::filesystem::exists(entry.path() / "scene.json")) continue;
        EXPECT_NO_THROW(loadScene(entry.path() / "scene.json")) << entry.path();
        ++count;
    }
    EXPECT_GE(count, 16);
}

}  // namespace
}  // namespace shadecheck::render
