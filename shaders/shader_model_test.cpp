// A BRDF Explorer file compiled and evaluated on lavapipe: compile errors name the user's line,
// the example GGX agrees with the built-in GGX, and the validators judge it at float32.
#include "shaders/shader_model.h"

#include <gtest/gtest.h>

#include "models/warps.h"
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

// A compile error in the isFunc block names its line in the .brdf file too.
TEST(ShaderModel, ACompileErrorInTheSamplerNamesItsLine) {
    const std::string text =
        "analytic\n"
        "::begin shader\n"
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(0.3); }\n"
        "::end shader\n"
        "# the sampler\n"
        "::begin isFunc\n"
        "vec3 sampleBRDF(float u, float v, vec3 n, vec3 t, vec3 b, out vec3 wi, out float pdf) {\n"
        "    wi = n; pdf = missingDensity;\n"
        "    return wi;\n"
        "}\n"
        "::end isFunc\n";
    try {
        brdfExplorerModel(parseBrdfExplorer(text, "sampler.brdf"), kGgxClaims, kDefaultVulkanDevice);
        ADD_FAILURE() << "compiled";
    } catch (const ShaderCompileError& e) {
        EXPECT_NE(std::string(e.what()).find("sampler.brdf:8:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("missingDensity"), std::string::npos) << e.what();
    }
}

// A function with the wrong signature fails where the generated main calls it, a line that is
// not the user's: the message then says what the convention expects.
TEST(ShaderModel, AWrongSignatureIsExplainedByTheSignaturesExpected) {
    const std::string brdf =
        "analytic\n"
        "::begin shader\n"
        "vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(0.3); }\n"
        "::end shader\n"
        "::begin isFunc\n"
        "vec3 sampleBRDF(float u, float v, out vec3 wi) { wi = vec3(0.0, 0.0, 1.0); return wi; }\n"
        "::end isFunc\n";
    try {
        brdfExplorerModel(parseBrdfExplorer(brdf, "wrong.brdf"), kGgxClaims, kDefaultVulkanDevice);
        ADD_FAILURE() << "compiled";
    } catch (const ShaderCompileError& e) {
        EXPECT_NE(std::string(e.what()).find("'sampleBRDF' : no matching overloaded function"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("it expects vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) and, in the "
                                             "isFunc block, vec3 sampleBRDF(float u, float v, vec3 normal, vec3 tangent, "
                                             "vec3 bitangent, out vec3 wi, out float pdf)"),
                  std::string::npos)
            << e.what();
    }
    const ShaderProgram plain{"wrong.glsl", {}, {"vec3 eval(vec3 wi) { return wi; }\n", 1}, ShaderConvention::Plain,
                              ShaderLanguage::Glsl, ShaderSampler::None, {}};
    try {
        compileProgram(plain);
        ADD_FAILURE() << "compiled";
    } catch (const ShaderCompileError& e) {
        EXPECT_NE(std::string(e.what()).find("it expects vec3 eval(vec3 wi, vec3 wo))"), std::string::npos) << e.what();
    }
    // An error in the user's own lines gets no such note.
    const ShaderProgram broken{"broken.glsl", {}, {"vec3 eval(vec3 wi, vec3 wo) { return wi * undefinedThing; }\n", 1},
                               ShaderConvention::Plain, ShaderLanguage::Glsl, ShaderSampler::None, {}};
    try {
        compileProgram(broken);
        ADD_FAILURE() << "compiled";
    } catch (const ShaderCompileError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.glsl:1:"), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find("it expects"), std::string::npos) << e.what();
    }
}

// The example Lambert's isFunc sampler draws its directions on the device: each record holds the
// direction, the density the sampler reported (cosθ/π, to float rounding) and f from BRDF; the
// model declares that it has no pdf(wi, wo), and pdf answers NaN.
TEST(ShaderModel, AnIsFuncSamplerDrawsOnTheDeviceAndReportsItsDensityOnlyAtItsSamples) {
    const ModelEntry model =
        brdfExplorerModel(readBrdfExplorerFile(kExamples / "lambert.brdf"), kGgxClaims, kDefaultVulkanDevice);
    EXPECT_EQ(model.info.samplerDensity, SamplerDensity::AtSamplesOnly);
    const ModelHandle handle = model.create(model.findPreset("typical")->values);
    EXPECT_EQ(handle.info().samplerDensity, SamplerDensity::AtSamplesOnly);
    const Vec3<double> wo = normalize(Vec3<double>(0.3, -0.2, 0.9));
    EXPECT_TRUE(std::isnan(handle.pdf({0.0, 0.0, 1.0}, wo)));
    std::vector<Vec2<double>> u;
    for (int i = 0; i < 64; ++i) u.push_back({(i + 0.5) / 64.0, std::fmod(i * 0.618034, 1.0)});
    const std::vector<double> uLobe(u.size(), 0.5);
    const auto drawn = handle.sampleBatch(wo, u, uLobe);
    int samples = 0;
    for (std::size_t k = 0; k < drawn.size(); ++k) {
        ASSERT_TRUE(drawn[k].has_value()) << k;
        const BrdfSample<double>& s = *drawn[k];
        ++samples;
        EXPECT_NEAR(length(s.wi), 1.0, 1e-6);
        EXPECT_NEAR(s.wi.z, std::sqrt(1.0 - u[k].x), 1e-6) << k;  // the sampler's cosθ = √(1 − u)
        EXPECT_NEAR(s.pdf, s.wi.z / kPi<double>, 1e-6) << k;
        EXPECT_NEAR(s.f.g, 0.8 / kPi<double>, 1e-7) << k;
        EXPECT_NEAR(s.weight.g, 0.8, 1e-5) << k;
    }
    EXPECT_EQ(samples, 64);
}

// Loaded for worker processes, a shader is compiled (errors surface) and its device looked up
// (the summary names it), but no evaluator exists: create throws instead of evaluating.
TEST(ShaderModel, InWorkersTheParentCompilesButOpensNoDevice) {
    const ModelEntry model = brdfExplorerModel(readBrdfExplorerFile(kExamples / "ggx.brdf"), kGgxClaims,
                                               kDefaultVulkanDevice, ShaderPlacement::InWorkers);
    EXPECT_NE(model.info.summary.find("on llvmpipe"), std::string::npos) << model.info.summary;
    ASSERT_NE(model.findPreset("typical"), nullptr);
    EXPECT_THROW(model.create(model.findPreset("typical")->values), std::logic_error);
    EXPECT_THROW(brdfExplorerModel(readBrdfExplorerFile(kExamples / "ggx.brdf"), kGgxClaims, "no-such-gpu",
                                   ShaderPlacement::InWorkers),
                 VulkanDeviceNotFound);
    const std::string broken = "analytic\n::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return q; }\n"
                               "::end shader\n";
    EXPECT_THROW(brdfExplorerModel(parseBrdfExplorer(broken, "q.brdf"), kGgxClaims, kDefaultVulkanDevice,
                                   ShaderPlacement::InWorkers),
                 ShaderCompileError);
}

TEST(ShaderModel, RunsOnLavapipeByDefaultAndNamesIt) {
    const ModelEntry model = brdfExplorerModel(readBrdfExplorerFile(kExamples / "ggx.brdf"), kGgxClaims, kDefaultVulkanDevice);
    EXPECT_EQ(model.info.name, "ggx");
    EXPECT_NE(model.info.summary.find("on llvmpipe"), std::string::npos) << model.info.summary;
    EXPECT_NE(model.info.summary.find(", driver "), std::string::npos) << "the driver is named too: " << model.info.summary;
    EXPECT_NE(model.info.summary.find("Mesa"), std::string::npos) << model.info.summary;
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

const std::filesystem::path kGlslExamples = GLSL_EXAMPLES_DIR;

// The GLSL GGX samples by its own sampleBrdf and pdf, on the device: a sample's record holds the
// shader's f and pdf at its direction, and pdf is the shader's, not the cosine's.
TEST(ShaderModel, AGlslSamplerIsTheShadersOwn) {
    const ModelEntry model = shaderFileModel(readShaderFile(kGlslExamples / "ggx.glsl"), kDefaultVulkanDevice);
    EXPECT_EQ(model.info.name, "ggx");
    EXPECT_TRUE(model.info.claims.reciprocal);
    const ModelHandle handle = model.create(model.findPreset("smooth")->values);
    const Vec3<double> wo = normalize(Vec3<double>{0.3, 0.1, 0.9});
    const std::vector<Vec2<double>> u = {{0.1, 0.2}, {0.5, 0.5}, {0.9, 0.7}};
    const std::vector<double> uLobe(u.size(), 0.5);
    const auto samples = handle.sampleBatch(wo, u, uLobe);
    for (const auto& s : samples) {
        ASSERT_TRUE(s.has_value());
        EXPECT_GT(s->wi.z, 0.0);
        // One float evaluation against another of the same formula: a few roundings of pdf and f.
        EXPECT_NEAR(s->pdf, handle.pdf(s->wi, wo), 1e-5 * s->pdf);
        EXPECT_NEAR(s->f.r, handle.eval(s->wi, wo).r, 1e-5 * s->f.r);
        // The cosine's pdf would be cosθi/π ≤ 0.32; a lobe of α = 0.04 peaks far above it.
        EXPECT_NE(s->pdf, cosineHemispherePdf(s->wi.z));
    }
    const std::vector<std::pair<Vec3<double>, Vec3<double>>> pairs = {{samples[0]->wi, wo}, {samples[1]->wi, wo}};
    const std::vector<double> batch = handle.pdfBatch(pairs);
    EXPECT_EQ(batch[0], handle.pdf(pairs[0].first, wo));
    EXPECT_EQ(batch[1], handle.pdf(pairs[1].first, wo));
}

// Against the built-in GGX, eval, pdf and sampling all agree (the GLSL samples visible normals as
// the built-in does); with alpha = roughness the same file fails.
TEST(ShaderModel, TheGlslGgxPassesTheWholeDifferentialCheckAndTheUnsquaredOneFailsIt) {
    const ModelEntry* ggx = findModel("cook-torrance-ggx-smith-correlated-schlick");
    ASSERT_NE(ggx, nullptr);
    const DifferentialConfig config;
    ASSERT_TRUE(config.comparePdf && config.compareSampling);
    const ModelEntry shader = shaderFileModel(readShaderFile(kGlslExamples / "ggx.glsl"), kDefaultVulkanDevice);
    const ValidationResult r = compareWithReference(shader, {shader.findPreset("typical")}, builtinReference(*ggx),
                                                    ParameterMap::parse("alpha=roughness^2"), config);
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.message << " worst " << r.worst.what;
    const ModelEntry unsquared =
        shaderFileModel(readShaderFile(kGlslExamples / "broken" / "ggx-unsquared.glsl"), kDefaultVulkanDevice);
    const ValidationResult u = compareWithReference(unsquared, {unsquared.findPreset("typical")}, builtinReference(*ggx),
                                                    ParameterMap::parse("alpha=roughness^2"), config);
    EXPECT_EQ(u.verdict, Verdict::Fail) << u.message;
}

}  // namespace
}  // namespace shadecheck::shaders
