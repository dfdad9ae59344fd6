// A user's function named like a GLSL built-in is renamed with every call of it, so that the
// desktop meaning (the user's function hides the built-in) survives glslang's Vulkan GLSL; calls
// of built-ins the user does not define, and comments, are left alone.
#include "shaders/builtin_names.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "shaders/shader_model.h"

namespace shadecheck::shaders {
namespace {

TEST(BuiltinNames, TheUsersDefinitionAndItsCallsAreRenamedAndNothingElse) {
    const std::string glsl =
        "// reflect(I, N) is ours: the opposite sign\n"
        "vec3 reflect(vec3 I, vec3 N) { return 2.0 * dot(N, I) * N - I; }\n"
        "float saturate(float x) { return clamp(x, 0.0, 1.0); }\n"
        "vec3 eval(vec3 wi, vec3 wo) { float m = float(max(wi.z, 0.0)); return reflect (wi, vec3(0.0, 0.0, m)); }\n";
    const RenamedGlsl renamed = renameUserBuiltins(glsl);
    EXPECT_EQ(renamed.names, std::set<std::string>{"reflect"});
    EXPECT_NE(renamed.text.find("vec3 shadecheckUser_reflect(vec3 I"), std::string::npos) << renamed.text;
    EXPECT_NE(renamed.text.find("return shadecheckUser_reflect (wi"), std::string::npos) << renamed.text;
    EXPECT_NE(renamed.text.find("// reflect(I, N) is ours"), std::string::npos) << "a comment is not code";
    EXPECT_NE(renamed.text.find("float(max(wi.z"), std::string::npos) << "a conversion is no definition of max";
    EXPECT_NE(renamed.text.find("clamp(x"), std::string::npos);
    EXPECT_EQ(std::count(renamed.text.begin(), renamed.text.end(), '\n'), std::count(glsl.begin(), glsl.end(), '\n'));
}

TEST(BuiltinNames, ACodeWithoutSuchFunctionsIsUnchanged) {
    const std::string glsl = "vec3 eval(vec3 wi, vec3 wo) { return vec3(pow(max(wi.z, 0.0), 2.0)); } /* reflect( */\n";
    const RenamedGlsl renamed = renameUserBuiltins(glsl);
    EXPECT_TRUE(renamed.names.empty());
    EXPECT_EQ(renamed.text, glsl);
}

// On lavapipe: the file's own reflect(), which returns a constant, is the one its BRDF calls.
TEST(BuiltinNames, ABrdfExplorerFileDefiningReflectCompilesAndCallsItsOwn) {
    const std::string text =
        "analytic\n"
        "::begin shader\n"
        "vec3 reflect(vec3 I, vec3 N) { return vec3(0.25); }\n"
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return reflect(L, N); }\n"
        "::end shader\n";
    const Claims none{.reciprocal = false, .energyConserving = false, .isotropic = false, .hasDeltaLobe = false};
    const ModelEntry model = brdfExplorerModel(parseBrdfExplorer(text, "own-reflect.brdf"), none, kDefaultVulkanDevice);
    const ModelHandle handle = model.create(model.findPreset("typical")->values);
    const Rgb<double> f = handle.eval(normalize(Vec3<double>{0.3, 0.2, 0.9}), Vec3<double>{0.0, 0.0, 1.0});
    EXPECT_EQ(f.r, 0.25);
    EXPECT_EQ(f.b, 0.25);
}

}  // namespace
}  // namespace shadecheck::shaders
