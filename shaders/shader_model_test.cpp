// A BRDF Explorer file compiled and evaluated on lavapipe: compile errors name the user's line,
// the example GGX agrees with the built-in GGX, and the validators judge it at float32.
#include "shaders/shader_model.h"

#include <gtest/gtest.h>

#include "shaders/glsl_program.h"
#include "validators/differential.h"
#include "validators/parameter_map.h"

namespace shadecheck::shaders {
namespace {

const std::filesystem::path kExamples = SHADER_EXAMPLES_DIR;

const Claims kGgxClaims{.reciprocal = true, .energyConserving = true, .isotropic = true, .hasDeltaLobe = false};

TEST(ShaderModel, ACompileErrorNamesTheUsersFileAndLine) {
    const std::string text =
        "analytic\n"
        "::begin parameters\n"
        "float kd 0 1 0.5\n"
        "::end parameters\n"
        "::begin shader\n"
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) {\n"
        "    return vec3(kd * undefinedThing);\n"
        "}\n"
        "::end shader\n";
    try {
        brdfExplorerModel(parseBrdfExplorer(text, "dir/broken.brdf"), kGgxClaims, kDefaultVulkanDevice);
        ADD_FAILURE() << "compiled";
    } catch (const ShaderCompileError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.brdf:7:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("undefinedThing"), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find("shadecheck-generated"), std::string::npos) << e.what();
    }
}

TEST(ShaderModel, RunsOnLavapipeByDefaultAndNamesIt) {
    const ModelEntry model = brdfExplorerModel(readBrdfExplorerFile(kExamples / "ggx.brdf"), kGgxClaims, kDefaultVulkanDevice);
    EXPECT_EQ(model.info.name, "ggx");
    EXPECT_NE(model.info.summary.find("llvmpipe"), std::string::npos) << model.info.summary;
    EXPECT_EQ(model.precision, DeclaredPrecision::Float32);
    EXPECT_THROW(brdfExplorerModel(readBrdfExplorerFile(kExamples / "ggx.brdf"), kGgxClaims, "no-such-gpu"),
                 VulkanDeviceNotFound);
}

// The example's f equals the built-in GGX at alpha = roughness^2 to float precision: the
// differential check, at the file's default setting (fresnel on).
TEST(ShaderModel, TheExampleGgxPassesTheDifferentialCheckAgainstTheBuiltInGgx) {
    const ModelEntry shader = brdfExplorerModel(readBrdfExplorerFile(kExamples / "ggx.brdf"), kGgxClaims, kDefaultVulkanDevice);
    const ModelEntry* ggx = findModel("cook-torrance-ggx-smith-correlated-schlick");
    ASSERT_NE(ggx, nullptr);
    DifferentialConfig config;
    config.comparePdf = config.compareSampling = false;
    const ValidationResult r = compareWithReference(shader, {shader.findPreset("typical")}, builtinReference(*ggx),
                                                    ParameterMap::parse("alpha=roughness^2"), config);
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.message << " figure " << r.figure << " worst " << r.worst.what;
    EXPECT_EQ(r.precision, "float32");

    const ValidationResult unsquared = compareWithReference(shader, {shader.findPreset("typical")}, builtinReference(*ggx),
                                                            ParameterMap::parse("alpha=roughness"), config);
    EXPECT_EQ(unsquared.verdict, Verdict::Fail) << "the map that forgets the square must fail";
}

}  // namespace
}  // namespace shadecheck::shaders
