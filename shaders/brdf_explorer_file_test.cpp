#include "shaders/brdf_explorer_file.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace shadecheck::shaders {
namespace {

const std::filesystem::path kExamples = SHADER_EXAMPLES_DIR;

TEST(BrdfExplorerFile, ReadsEveryParameterTypeAndTheShaderWithItsLines) {
    const BrdfExplorerFile f = readBrdfExplorerFile(kExamples / "ggx.brdf");
    ASSERT_EQ(f.parameters.size(), 3u);
    EXPECT_EQ(f.parameters[0].name, "roughness");
    EXPECT_EQ(f.parameters[0].kind, ShaderParameterKind::Float);
    EXPECT_EQ(f.parameters[0].min, 0.1);
    EXPECT_EQ(f.parameters[0].max, 1.0);
    EXPECT_EQ(f.parameters[0].defaultValue.r, 0.5);
    EXPECT_EQ(f.parameters[0].line, 10);
    EXPECT_EQ(f.parameters[1].kind, ShaderParameterKind::Color);
    EXPECT_EQ(f.parameters[1].defaultValue.g, 0.6);
    EXPECT_EQ(f.parameters[2].kind, ShaderParameterKind::Bool);
    EXPECT_EQ(f.parameters[2].defaultValue.r, 1.0);
    EXPECT_EQ(f.shader.firstLine, 16);
    EXPECT_NE(f.shader.text.find("vec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y)"), std::string::npos);
    EXPECT_FALSE(f.sampler.has_value());
    const auto schema = schemaOf(f.parameters);
    ASSERT_EQ(schema.size(), 3u);
    EXPECT_EQ(schema[1].kind, ParameterKind::Color);
    EXPECT_EQ(schema[2].min, 0.0);
    EXPECT_EQ(schema[2].max, 1.0);
}

TEST(BrdfExplorerFile, CommentsAnIsFuncBlockAndCrlfLinesAreRead) {
    const std::string text =
        "# a comment first\r\nanalytic\r\n\r\n::begin parameters\r\n# kd below\r\nfloat kd 0 1 0.5\r\n::end parameters\r\n"
        "::begin shader\r\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(kd / 3.14159265); }\r\n"
        "::end shader\r\n::begin isFunc\r\nvec3 sampleBRDF(float u, float v, vec3 n, vec3 t, vec3 b, out vec3 wi, out float pdf)"
        " { wi = n; pdf = 1.0; return vec3(0.0); }\r\n::end isFunc\r\n";
    const BrdfExplorerFile f = parseBrdfExplorer(text, "inline.brdf");
    ASSERT_EQ(f.parameters.size(), 1u);
    EXPECT_EQ(f.parameters[0].line, 6);
    EXPECT_EQ(f.shader.firstLine, 9);
    ASSERT_TRUE(f.sampler.has_value());
    EXPECT_EQ(f.sampler->firstLine, 12);
    EXPECT_NE(f.sampler->text.find("sampleBRDF"), std::string::npos);
}

// Each malformed file is refused naming the file, the line and what was expected.
TEST(BrdfExplorerFile, MalformedFilesNameTheLineAndTheProblem) {
    const std::string shader = "::begin shader\nvec3 BRDF(vec3 L, vec3 V, vec3 N, vec3 X, vec3 Y) { return vec3(0.0); }\n::end shader\n";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"", "bad.brdf:0: expected 'analytic' (a BRDF Explorer analytic BRDF): the file has none"},
        {"measured\n", "bad.brdf:1: expected 'analytic'"},
        {"analytic\n::begin parameters\nfloat n 1 1000\n::end parameters\n" + shader,
         "bad.brdf:3: expected 'float NAME MIN MAX DEFAULT', got 4 words"},
        {"analytic\n::begin parameters\nfloat n 1 1000 2000\n::end parameters\n" + shader,
         "bad.brdf:3: the default of 'n', 2000, is outside its range [1, 1000]"},
        {"analytic\n::begin parameters\nfloat n 5 1 2\n::end parameters\n" + shader,
         "bad.brdf:3: the range of 'n' is [5, 1]; the minimum must be below the maximum"},
        {"analytic\n::begin parameters\nfloat n 1 x 2\n::end parameters\n" + shader,
         "bad.brdf:3: the maximum of 'n' is 'x', not a finite number"},
        {"analytic\n::begin parameters\ncolor Cd 0.5 1.5 0\n::end parameters\n" + shader,
         "bad.brdf:3: channel G of 'Cd' is 1.5, outside [0, 1]"},
        {"analytic\n::begin parameters\nbool b maybe\n::end parameters\n" + shader,
         "bad.brdf:3: the default of bool 'b' is 'maybe' (0, 1, true or false)"},
        {"analytic\n::begin parameters\nint n 1 2 1\n::end parameters\n" + shader,
         "bad.brdf:3: unknown parameter type 'int' (float, color or bool)"},
        {"analytic\n::begin parameters\nfloat gl_x 0 1 0\n::end parameters\n" + shader,
         "bad.brdf:3: parameter name 'gl_x' is not a GLSL identifier"},
        {"analytic\n::begin parameters\nfloat n 0 1 0\nfloat n 0 1 1\n::end parameters\n" + shader,
         "bad.brdf:4: parameter 'n' is declared twice (first at line 3)"},
        {"analytic\n::begin shader\nvec3 BRDF() {}\n", "bad.brdf:3: the file ends inside the shader block opened at line 2"},
        {"analytic\n::begin shader\n::begin parameters\n", "bad.brdf:3: '::begin parameters' inside the shader block"},
        {"analytic\n::end shader\n", "bad.brdf:2: '::end shader' outside any block"},
        {"analytic\n::begin textures\n", "bad.brdf:2: unknown block 'textures' (parameters, shader or isFunc)"},
        {"analytic\nfloat n 0 1 0\n", "bad.brdf:2: unexpected text outside a ::begin ... ::end block: 'float n 0 1 0'"},
        {"analytic\n::begin parameters\n::end parameters\n", "bad.brdf:3: no '::begin shader' block"},
        {"analytic\n" + shader + shader, "bad.brdf:5: a second shader block"},
    };
    for (const auto& [text, expected] : cases) {
        try {
            parseBrdfExplorer(text, "bad.brdf");
            ADD_FAILURE() << "accepted:\n" << text;
        } catch (const ShaderFileError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what() << "\nexpected: " << expected;
        }
    }
}

TEST(BrdfExplorerFile, AnUnreadableFileIsNamed) {
    try {
        readBrdfExplorerFile(kExamples / "no-such.brdf");
        ADD_FAILURE() << "no error";
    } catch (const ShaderFileError& e) {
        EXPECT_NE(std::string(e.what()).find("no-such.brdf: no such file"), std::string::npos) << e.what();
    }
    EXPECT_THROW(readBrdfExplorerFile(kExamples), ShaderFileError);  // a folder
}

}  // namespace
}  // namespace shadecheck::shaders
