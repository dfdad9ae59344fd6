// `shadecheck validate --brdf-explorer` and `--glsl` as a user runs them: the example GGX on
// lavapipe passes the validators it claims and the differential check against the built-in GGX;
// the same file with alpha = roughness fails that check; without --claims every property of a
// .brdf file is reported unclaimed; each broken example fails the validator of its fault.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <set>

#include "cli/cli_test_support.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using test::runShadecheck;
using ShaderCommands = test::CommandTest;

const fs::path kExamples = SHADECHECK_EXAMPLES_DIR;
const fs::path kGlslExamples = SHADECHECK_GLSL_EXAMPLES_DIR;
const fs::path kHlslExamples = SHADECHECK_HLSL_EXAMPLES_DIR;

std::vector<std::string> differentialAgainstGgx(const fs::path& file) {
    return {"validate", "--brdf-explorer", file.string(), "--reference", "cook-torrance-ggx-smith-correlated-schlick",
            "--map", "alpha=roughness^2", "--validator", "differential", "--diff-eval-only", "--preset", "typical"};
}

TEST_F(ShaderCommands, TheExampleGgxPassesWhatItClaimsAtFloat32AndItsReproduceLinesNameTheFile) {
    const fs::path json = dir_ / "ggx.json";
    const ChildOutcome run = runShadecheck({"validate", "--brdf-explorer", (kExamples / "ggx.brdf").string(), "--claims",
                                            "reciprocal,energy-conserving,isotropic", "--validator", "reciprocity",
                                            "--json", json.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    const Report report = readJsonReport(json);
    ASSERT_FALSE(report.results.empty());
    for (const auto& r : report.results) {
        EXPECT_EQ(r.verdict, Verdict::Pass) << r.preset << ": " << r.message;
        EXPECT_EQ(r.model, "ggx");
        EXPECT_EQ(r.precision, "float32");
        EXPECT_EQ(r.reproduce.rfind("shadecheck validate --brdf-explorer " + (kExamples / "ggx.brdf").string() +
                                        " --claims reciprocal,energy-conserving,isotropic --model ggx --preset ",
                                    0),
                  0u)
            << r.reproduce;
    }
}

TEST_F(ShaderCommands, WithoutClaimsAHoldingPropertyIsAnUnexpectedPass) {
    const fs::path json = dir_ / "unclaimed.json";
    const ChildOutcome run = runShadecheck({"validate", "--brdf-explorer", (kExamples / "ggx.brdf").string(), "--validator",
                                            "reciprocity", "--preset", "typical", "--json", json.string()});
    const Report report = readJsonReport(json);
    ASSERT_EQ(report.results.size(), 1u) << run.output << run.errorOutput;
    EXPECT_FALSE(report.results[0].claimed);
    EXPECT_EQ(report.results[0].verdict, Verdict::UnexpectedPass);
}

TEST_F(ShaderCommands, TheDifferentialCheckPassesTheGgxAndFailsTheOneThatForgotToSquare) {
    const ChildOutcome right = runShadecheck(differentialAgainstGgx(kExamples / "ggx.brdf"));
    EXPECT_EQ(right.exitCode, 0) << right.output << right.errorOutput;
    EXPECT_NE(right.output.find("PASS  differential  ggx/typical  [float32]"), std::string::npos) << right.output;
    const ChildOutcome unsquared = runShadecheck(differentialAgainstGgx(kExamples / "broken" / "ggx-unsquared.brdf"));
    EXPECT_EQ(unsquared.exitCode, 1) << unsquared.output << unsquared.errorOutput;
    EXPECT_NE(unsquared.output.find("FAIL  differential  ggx-unsquared/typical"), std::string::npos) << unsquared.output;
}

// Each broken example is rejected by the validator its fault belongs to, and only claimed
// properties are judged: the correct Lambert passes every validator.
TEST_F(ShaderCommands, EachBrokenExampleFailsItsValidatorAndTheCorrectLambertPassesAll) {
    const std::string claims = "reciprocal,energy-conserving,isotropic";
    const ChildOutcome lambert =
        runShadecheck({"validate", "--brdf-explorer", (kExamples / "lambert.brdf").string(), "--claims", claims});
    EXPECT_EQ(lambert.exitCode, 0) << lambert.output << lambert.errorOutput;
    const std::vector<std::pair<std::string, std::string>> broken = {{"lambert-no-inv-pi", "energy"},
                                                                      {"lambert-negative-at-grazing", "finiteness"},
                                                                      {"ggx-asymmetric", "reciprocity"},
                                                                      {"ggx-anisotropic", "isotropy"},
                                                                      {"lambert-isfunc-no-inv-pi", "sampling"}};
    for (const auto& [name, validator] : broken) {
        const ChildOutcome run =
            runShadecheck({"validate", "--brdf-explorer", (kExamples / "broken" / (name + ".brdf")).string(), "--claims",
                           claims, "--validator", validator, "--preset", "typical"});
        EXPECT_EQ(run.exitCode, 1) << name << "\n" << run.output << run.errorOutput;
        EXPECT_NE(run.output.find("FAIL  " + validator + "  " + name + "/typical"), std::string::npos) << run.output;
    }
}

// The example Lambert's isFunc sampler is judged by its samples (it has no pdf(wi, wo)): the
// sampling validator compares each cell's importance-sampled reflectance with its quadrature, and
// the differential check compares eval and the sample distribution, not pdf.
TEST_F(ShaderCommands, AnIsFuncSamplerIsJudgedByItsSamples) {
    const ChildOutcome run =
        runShadecheck({"validate", "--brdf-explorer", (kExamples / "lambert.brdf").string(), "--claims",
                       "reciprocal,energy-conserving,isotropic", "--preset", "typical", "--validator", "sampling",
                       "--reference", "lambert", "--verbose"});
    EXPECT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    EXPECT_NE(run.output.find("PASS  sampling  lambert/typical  [float32]  min p-value over incidences (reflectance per cell"),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("reflectance estimate 0.8 vs quadrature 0.8"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("PASS  differential  lambert/typical"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("compared: eval, sample distribution at 1 parameter settings of the candidate (pdf not "
                              "compared: the candidate's sampler reports its density only at its samples)"),
              std::string::npos)
        << run.output;
}

// Every validator on lavapipe, at the sharpest lobe the file allows (roughness 0.1, α = 0.01): all
// pass, claimed, at float32, each reproduce line naming the file. (Every preset: the examples
// project, examples/conformance.)
TEST_F(ShaderCommands, TheGlslGgxPassesEveryValidatorWithItsOwnSampler) {
    const fs::path json = dir_ / "glsl.json";
    const fs::path file = kGlslExamples / "ggx.glsl";
    const ChildOutcome run =
        runShadecheck({"validate", "--glsl", file.string(), "--preset", "roughness-min", "--json", json.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    const Report report = readJsonReport(json);
    std::set<std::string> validators;
    for (const auto& r : report.results) {
        EXPECT_EQ(r.verdict, Verdict::Pass) << r.validator << " " << r.preset << ": " << r.message;
        EXPECT_TRUE(r.claimed) << r.validator;
        EXPECT_EQ(r.precision, "float32");
        EXPECT_EQ(r.reproduce.rfind("shadecheck validate --glsl " + file.string() + " --model ggx --preset ", 0), 0u)
            << r.reproduce;
        validators.insert(r.validator);
        EXPECT_EQ(r.preset, "roughness-min");
        // The report names the device and the driver each result was computed on.
        ASSERT_FALSE(r.notes.empty());
        EXPECT_NE(r.notes.front().find("on llvmpipe"), std::string::npos) << r.notes.front();
        EXPECT_NE(r.notes.front().find(", driver "), std::string::npos) << r.notes.front();
    }
    for (const char* v : {"reciprocity", "energy", "furnace", "finiteness", "isotropy", "sampling", "stability"})
        EXPECT_TRUE(validators.count(v)) << v;
}

// Over every preset (the sweep reaches α = 1 with wi and wo near the horizon facing each other,
// where the shader's dot(wi, normalize(wi + wo)) is sensitive to the rounding of its inputs and
// the reference's |wi + wo|/2 is not: the candidate's own condition is allowed for).
TEST_F(ShaderCommands, TheGlslDifferentialCheckWithPdfAndSamplingPassesTheGgxAndFailsTheUnsquaredOne) {
    auto differential = [](const fs::path& file) {
        return runShadecheck({"validate", "--glsl", file.string(), "--reference", "cook-torrance-ggx-smith-correlated-schlick",
                              "--map", "alpha=roughness^2", "--validator", "differential"});
    };
    const ChildOutcome right = differential(kGlslExamples / "ggx.glsl");
    EXPECT_EQ(right.exitCode, 0) << right.output << right.errorOutput;
    EXPECT_NE(right.output.find("PASS  differential  ggx/sweep  [float32]"), std::string::npos) << right.output;
    const ChildOutcome unsquared = differential(kGlslExamples / "broken" / "ggx-unsquared.glsl");
    EXPECT_EQ(unsquared.exitCode, 1) << unsquared.output << unsquared.errorOutput;
    EXPECT_NE(unsquared.output.find("FAIL  differential  ggx-unsquared/sweep"), std::string::npos) << unsquared.output;
}

// A pdf without the reflection's Jacobian: the sampler's records agree with it, the directions do
// not follow it.
TEST_F(ShaderCommands, TheGlslSamplerWhosePdfForgotTheJacobianFailsSampling) {
    const ChildOutcome run = runShadecheck({"validate", "--glsl", (kGlslExamples / "broken" / "ggx-pdf-no-jacobian.glsl").string(),
                                            "--validator", "sampling", "--preset", "typical"});
    EXPECT_EQ(run.exitCode, 1) << run.output << run.errorOutput;
    EXPECT_NE(run.output.find("FAIL  sampling  ggx-pdf-no-jacobian/typical"), std::string::npos) << run.output;
}

// A shader that outruns the time limit (a loop of 1e8 sines per evaluation when `slow` is on)
// fails the case it was running with how its process ended; the cases after it run in new
// processes, and the run ends with every verdict in the report. So does its differential check.
TEST_F(ShaderCommands, AShaderThatHangsFailsItsCaseAndTheRunGoesOn) {
    const fs::path glsl = dir_ / "slow.glsl";
    std::ofstream(glsl) << "vec3 eval(vec3 wi, vec3 wo)\n"
                           "{\n"
                           "    float x = wi.z;\n"
                           "    int n = slow ? 100000000 : 0;\n"
                           "    for (int i = 0; i < n; ++i) x = sin(x * 1.618 + 0.1);\n"
                           "    return vec3(0.1) * (1.0 + 0.0001 * x);\n"
                           "}\n";
    std::ofstream(dir_ / "slow.json") << R"({"parameters": [{"name": "slow", "type": "bool", "default": true}]})";
    const fs::path json = dir_ / "slow-report.json";
    const ChildOutcome run = runShadecheck({"validate", "--glsl", glsl.string(), "--validator", "energy",
                                            "--plugin-timeout", "2", "--json", json.string()});
    // The differential check runs the shader in a child too.
    const ChildOutcome differential = runShadecheck({"validate", "--glsl", glsl.string(), "--preset", "typical",
                                                     "--reference", "lambert", "--validator", "differential",
                                                     "--plugin-timeout", "2"});
    EXPECT_EQ(differential.exitCode, 1) << differential.output << differential.errorOutput;
    EXPECT_NE(differential.output.find("FAIL  differential  slow/sweep"), std::string::npos) << differential.output;
    EXPECT_NE(differential.output.find("the shader's process did not finish within the time limit"), std::string::npos)
        << differential.output;
    EXPECT_EQ(run.exitCode, 1) << run.output << run.errorOutput;
    const Report report = readJsonReport(json);
    ASSERT_EQ(report.results.size(), 3u) << run.output;  // typical, slow-min, slow-max
    for (const auto& r : report.results) {
        const bool slow = r.preset != "slow-min";
        EXPECT_EQ(r.verdict, slow ? Verdict::Fail : Verdict::UnexpectedPass) << r.preset << ": " << r.message;
        if (slow) {
            EXPECT_NE(r.message.find("the shader's process did not finish within the time limit"), std::string::npos)
                << r.message;
        }
        EXPECT_EQ(r.reproduce.rfind("shadecheck validate --glsl " + glsl.string() + " --model slow --preset " + r.preset, 0), 0u)
            << r.reproduce;
    }
}

// A shader whose pipeline the driver takes minutes to make (lavapipe's LLVM compiling 30000
// unrolled sines: not done after 120 s on this 2-core machine, 2 GB by then): the parent only
// compiles it to SPIR-V, so the run does not wait on the driver; each case's child is stopped at
// the limit, and every validator of the shader fails on that one hang; the report holds them all.
// (That the parent makes no pipeline is shaders.ShaderModel.InWorkersTheParentCompilesButOpensNoDevice;
// a parent that did would hang here until CTest's timeout.)
TEST_F(ShaderCommands, AShaderWhosePipelineNeverFinishesFailsItsCasesAndTheReportIsWritten) {
    const fs::path glsl = dir_ / "unrolled.glsl";
    std::ofstream(glsl) << "#extension GL_EXT_control_flow_attributes : require\n"
                           "vec3 eval(vec3 wi, vec3 wo)\n"
                           "{\n"
                           "    float x = wi.z;\n"
                           "    [[unroll]] for (int i = 0; i < 30000; ++i) x = sin(x * 1.0001 + float(i));\n"
                           "    return vec3(0.3 + 1e-30 * abs(x));\n"
                           "}\n";
    std::ofstream(dir_ / "unrolled.json") << R"({"parameters": []})";
    const fs::path json = dir_ / "unrolled-report.json";
    const ChildOutcome run =
        runShadecheck({"validate", "--glsl", glsl.string(), "--plugin-timeout", "2", "--json", json.string()});
    EXPECT_EQ(run.exitCode, 1) << run.output << run.errorOutput;
    const Report report = readJsonReport(json);
    ASSERT_EQ(report.results.size(), 7u) << run.output;  // every validator of its one preset
    for (const auto& r : report.results) {
        EXPECT_EQ(r.verdict, Verdict::Fail) << r.validator << ": " << r.message;
        EXPECT_NE(r.message.find("the shader's process did not finish within the time limit while the driver was "
                                 "making the compute pipeline"),
                  std::string::npos)
            << r.message;
    }
}

// Pinned values of the GLSL GGX: the same shader passes against them; a changed one under the
// same name (the square of the roughness forgotten) fails.
TEST_F(ShaderCommands, PinnedReferenceValuesOfAGlslShaderCatchAChange) {
    const fs::path pins = dir_ / "pins.json";
    const ChildOutcome written = runShadecheck({"validate", "--glsl", (kGlslExamples / "ggx.glsl").string(),
                                                "--preset", "typical", "--write-reference-values", pins.string()});
    ASSERT_EQ(written.exitCode, 0) << written.output << written.errorOutput;
    const ChildOutcome same = runShadecheck({"validate", "--glsl", (kGlslExamples / "ggx.glsl").string(),
                                             "--reference-values", pins.string(), "--validator", "differential"});
    EXPECT_EQ(same.exitCode, 0) << same.output << same.errorOutput;
    fs::create_directories(dir_ / "changed");
    fs::copy_file(kGlslExamples / "broken" / "ggx-unsquared.glsl", dir_ / "changed" / "ggx.glsl");
    fs::copy_file(kGlslExamples / "broken" / "ggx-unsquared.json", dir_ / "changed" / "ggx.json");
    const ChildOutcome changed = runShadecheck({"validate", "--glsl", (dir_ / "changed" / "ggx.glsl").string(),
                                                "--reference-values", pins.string(), "--validator", "differential"});
    EXPECT_EQ(changed.exitCode, 1) << changed.output << changed.errorOutput;
    EXPECT_NE(changed.output.find("FAIL  differential  ggx/"), std::string::npos) << changed.output;
}

// The same GGX in HLSL, through glslang's HLSL front end: every validator passes at the sharpest
// lobe, the differential check over every preset passes, and the same file with alpha = roughness
// fails it.
TEST_F(ShaderCommands, TheHlslGgxPassesEveryValidatorAndTheDifferentialCheck) {
    const fs::path file = kHlslExamples / "ggx.hlsl";
    const fs::path json = dir_ / "hlsl.json";
    const ChildOutcome run =
        runShadecheck({"validate", "--hlsl", file.string(), "--preset", "roughness-min", "--json", json.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    const Report report = readJsonReport(json);
    EXPECT_EQ(report.results.size(), 7u);
    for (const auto& r : report.results) {
        EXPECT_EQ(r.verdict, Verdict::Pass) << r.validator << ": " << r.message;
        EXPECT_EQ(r.reproduce.rfind("shadecheck validate --hlsl " + file.string() + " --model ggx ", 0), 0u) << r.reproduce;
    }
    auto differential = [](const fs::path& hlsl) {
        return runShadecheck({"validate", "--hlsl", hlsl.string(), "--reference", "cook-torrance-ggx-smith-correlated-schlick",
                              "--map", "alpha=roughness^2", "--validator", "differential"});
    };
    const ChildOutcome right = differential(file);
    EXPECT_EQ(right.exitCode, 0) << right.output << right.errorOutput;
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (std::size_t at = text.find("roughness * roughness"); at != std::string::npos; at = text.find("roughness * roughness"))
        text.replace(at, 21, "roughness");
    std::ofstream(dir_ / "ggx.hlsl") << text;
    fs::copy_file(kHlslExamples / "ggx.json", dir_ / "ggx.json");
    const ChildOutcome unsquared = differential(dir_ / "ggx.hlsl");
    EXPECT_EQ(unsquared.exitCode, 1) << unsquared.output << unsquared.errorOutput;
    EXPECT_NE(unsquared.output.find("FAIL  differential  ggx/sweep"), std::string::npos) << unsquared.output;
}

}  // namespace
}  // namespace shadecheck
