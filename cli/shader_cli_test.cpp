// `shadecheck validate --brdf-explorer` as a user runs it: the example GGX on lavapipe passes the
// validators it claims and the differential check against the built-in GGX; the same file with
// alpha = roughness fails that check; without --claims every property is reported unclaimed.
#include <gtest/gtest.h>

#include "cli/cli_test_support.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using test::runShadecheck;
using ShaderCommands = test::CommandTest;

const fs::path kExamples = SHADECHECK_EXAMPLES_DIR;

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
                                                                      {"ggx-anisotropic", "isotropy"}};
    for (const auto& [name, validator] : broken) {
        const ChildOutcome run =
            runShadecheck({"validate", "--brdf-explorer", (kExamples / "broken" / (name + ".brdf")).string(), "--claims",
                           claims, "--validator", validator, "--preset", "typical"});
        EXPECT_EQ(run.exitCode, 1) << name << "\n" << run.output << run.errorOutput;
        EXPECT_NE(run.output.find("FAIL  " + validator + "  " + name + "/typical"), std::string::npos) << run.output;
    }
}

}  // namespace
}  // namespace shadecheck
