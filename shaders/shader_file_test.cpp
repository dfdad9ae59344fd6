// Plain GLSL files and their JSON descriptions: what the example declares is read as written, a
// file without a description is a model without parameters or claims, and every malformed
// description is refused naming the file and the JSON Pointer of the value.
#include "shaders/shader_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace shadecheck::shaders {
namespace {

const std::filesystem::path kGlslExamples = GLSL_EXAMPLES_DIR;
const std::filesystem::path kHlslExamples = HLSL_EXAMPLES_DIR;

const char* const kLambert = "vec3 eval(vec3 wi, vec3 wo) { return vec3(kd / 3.14159265); }\n";

ShaderFile parsed(const std::string& description) {
    return parseShaderFile(kLambert, "dir/lambert.glsl", ShaderLanguage::Glsl, description, "dir/lambert.json");
}

TEST(ShaderFile, ReadsTheExampleAndItsDescription) {
    const ShaderFile f = readShaderFile(kGlslExamples / "ggx.glsl");
    EXPECT_EQ(f.name, "ggx");
    EXPECT_TRUE(f.claims.reciprocal && f.claims.energyConserving && f.claims.isotropic);
    EXPECT_FALSE(f.claims.hasDeltaLobe);
    EXPECT_EQ(f.program.sampler, ShaderSampler::PdfAndSample);
    EXPECT_EQ(f.program.convention, ShaderConvention::Plain);
    ASSERT_EQ(f.program.parameters.size(), 2u);
    EXPECT_EQ(f.program.parameters[0].kind, ShaderParameterKind::Float);
    EXPECT_EQ(f.program.parameters[0].min, 0.1);
    EXPECT_EQ(f.program.parameters[1].kind, ShaderParameterKind::Color);
    EXPECT_EQ(f.program.parameters[1].defaultValue.b, 0.3);
    ASSERT_EQ(f.presets.size(), 3u);
    EXPECT_EQ(f.presets[1].name, "smooth");
    EXPECT_EQ(f.presets[1].values.scalar("roughness"), 0.2);
    EXPECT_EQ(f.presets[1].values.color("f0").g, 0.6) << "a preset takes the defaults of what it does not name";
    EXPECT_EQ(f.presets[2].values.color("f0").r, 1.0);
    EXPECT_EQ(f.presets[2].values.scalar("roughness"), 0.5);
    // The #version line is blanked, the lines after it keep their numbers.
    EXPECT_EQ(f.program.source.text.find("#version"), std::string::npos);
    std::ifstream in(kGlslExamples / "ggx.glsl");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(std::count(f.program.source.text.begin(), f.program.source.text.end(), '\n'),
              std::count(text.begin(), text.end(), '\n'));
}

TEST(ShaderFile, WithoutADescriptionTheModelHasNoParametersAndClaimsNothing) {
    const ShaderFile f = parseShaderFile("vec3 eval(vec3 wi, vec3 wo) { return vec3(0.3183); }\n", "dir/white.glsl", ShaderLanguage::Glsl, std::nullopt,
                                 "dir/white.json");
    EXPECT_EQ(f.name, "white");
    EXPECT_TRUE(f.program.parameters.empty());
    EXPECT_TRUE(f.presets.empty());
    EXPECT_FALSE(f.claims.reciprocal || f.claims.energyConserving || f.claims.isotropic || f.claims.hasDeltaLobe);
    EXPECT_EQ(f.program.sampler, ShaderSampler::None);
}

TEST(ShaderFile, ADescriptionNamesTheModelAndItsPresets) {
    const ShaderFile f = parsed(R"({"name": "my-lambert", "summary": "Lambert in GLSL",
        "parameters": [{"name": "kd", "type": "float", "min": 0, "max": 1, "default": 0.5},
                       {"name": "tint", "type": "color", "default": [1, 0.5, 0.25]},
                       {"name": "halve", "type": "bool", "default": true}],
        "presets": [{"name": "white", "values": {"kd": 1, "halve": false}, "lossless": true, "note": "the furnace"}]})");
    EXPECT_EQ(f.name, "my-lambert");
    EXPECT_EQ(f.summary, "Lambert in GLSL");
    ASSERT_EQ(f.presets.size(), 1u);
    EXPECT_TRUE(f.presets[0].lossless);
    EXPECT_EQ(f.presets[0].values.scalar("kd"), 1.0);
    EXPECT_EQ(f.presets[0].values.scalar("halve"), 0.0);
    EXPECT_EQ(f.presets[0].values.color("tint").b, 0.25);
    ASSERT_EQ(f.program.parameters.size(), 3u);
    EXPECT_EQ(f.program.parameters[2].kind, ShaderParameterKind::Bool);
    EXPECT_EQ(f.program.parameters[2].defaultValue.r, 1.0);
    EXPECT_EQ(f.presets[0].note, "the furnace");
}

TEST(ShaderFile, MalformedDescriptionsNameTheFileAndTheValue) {
    const std::string kd = R"({"name": "kd", "type": "float", "min": 0, "max": 1, "default": 0.5})";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"[]", "lambert.json: /: expected an object"},
        {R"({"parameters": [{"name": "kd", "type": "vec2", "default": 0}]})", "/parameters/0/type: unknown parameter type \"vec2\""},
        {R"({"parameters": [{"name": "kd", "type": "float", "min": 1, "max": 0, "default": 0.5}]})",
         "/parameters/0/max: the maximum must be above the minimum"},
        {R"({"parameters": [{"name": "c", "type": "color", "min": 0, "default": [1, 1, 1]}]})",
         "/parameters/0/min: only a float parameter has a range"},
        {R"({"parameters": [{"name": "c", "type": "color", "default": [1, 1]}]})", "/parameters/0/default: expected [r, g, b]"},
        {R"({"parameters": [{"name": "c", "type": "color", "default": [1, 2, 1]}]})", "/parameters/0/default/1: value 2 out of range"},
        {R"({"parameters": [{"name": "b", "type": "bool", "default": 1}]})", "/parameters/0/default: expected"},
        {R"({"parameters": [)" + kd + ", " + kd + "]}", "/parameters/1/name: a second parameter named \"kd\""},
        {R"({"parameters": [{"name": "2kd", "type": "float", "min": 0, "max": 1, "default": 0.5}]})",
         "/parameters/0/name: \"2kd\" is not a GLSL identifier"},
        {R"({"parameters": [)" + kd + R"(], "presets": [{"name": "a"}, {"name": "a"}]})", "/presets/1/name: a second preset named \"a\""},
        {R"({"parameters": [)" + kd + R"(], "presets": [{"name": "a", "values": {"kd": 2}}]})", "/presets/0/values/kd: value 2 out of range"},
        {R"({"presets": [{"name": "a", "values": {"kd": 0.5}}]})", "/presets/0/values/kd: no parameter is named \"kd\""},
        {R"({"name": "My GGX"})", "/name: \"My GGX\" is not a model name"},
        {R"({"summary": "two\nlines"})", "/summary: holds the control character 10"},
        {R"({"claims": ["reciprocal", "energy-preserving"]})", "/claims/1: unknown claim \"energy-preserving\""},
        {R"({"claims": "reciprocal"})", "/claims: expected an array"},
        {R"({"parameters": [{"name": "kd", "type": "float", "min": 0, "max": 1, "default": 0.5, "unit": "1"}]})",
         "/parameters/0/unit: unknown key 'unit'"},
    };
    for (const auto& [description, expected] : cases) {
        try {
            parsed(description);
            ADD_FAILURE() << "accepted " << description;
        } catch (const ShaderFileError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << description << "\n" << e.what();
            EXPECT_EQ(std::string(e.what()).rfind("dir/lambert.json: ", 0), 0u) << e.what();
        }
    }
}

TEST(ShaderFile, TheConventionsFunctionsAreRequiredAndASamplerIsPdfWithSampleBrdf) {
    auto refusal = [](const std::string& glsl) {
        try {
            parseShaderFile(glsl, "dir/f.glsl", ShaderLanguage::Glsl, std::nullopt, "dir/f.json");
        } catch (const ShaderFileError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(refusal("vec3 evaluate(vec3 wi, vec3 wo) { return vec3(0.3); }").find("dir/f.glsl: defines no eval function"),
              std::string::npos);
    const std::string eval = "vec3 eval(vec3 wi, vec3 wo) { return vec3(0.3); }\n";
    EXPECT_NE(refusal(eval + "float pdf(vec3 wi, vec3 wo) { return 1.0; }").find("defines pdf but no sampleBrdf"),
              std::string::npos);
    EXPECT_NE(refusal(eval + "bool sampleBrdf(vec2 u, vec3 wo, out vec3 wi, out float p) { return false; }")
                  .find("defines sampleBrdf but no pdf"),
              std::string::npos);
    EXPECT_NE(refusal(eval).find("accepted"), std::string::npos);
    try {
        parseShaderFile(eval, "dir/My_Shader.glsl", ShaderLanguage::Glsl, std::nullopt, "dir/My_Shader.json");
        ADD_FAILURE() << "a file name that is no model name was taken as one";
    } catch (const ShaderFileError& e) {
        EXPECT_NE(std::string(e.what()).find("give one as \"name\" in My_Shader.json"), std::string::npos) << e.what();
    }
}

TEST(ShaderFile, AnHlslFileIsReadAsHlslWithTheSameConvention) {
    const ShaderFile f = readShaderFile(kHlslExamples / "ggx.hlsl");
    EXPECT_EQ(f.program.language, ShaderLanguage::Hlsl);
    EXPECT_EQ(f.program.convention, ShaderConvention::Plain);
    EXPECT_EQ(f.program.sampler, ShaderSampler::PdfAndSample);
    EXPECT_EQ(f.name, "ggx");
    EXPECT_EQ(f.program.parameters.size(), 2u);
    EXPECT_EQ(readShaderFile(kGlslExamples / "ggx.glsl").program.language, ShaderLanguage::Glsl);
}

}  // namespace
}  // namespace shadecheck::shaders
