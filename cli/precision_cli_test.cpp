// Declared precision, end to end: a correct GGX computed in float passes when judged as float32
// and fails when judged as float64; a 2% asymmetry planted in it is still caught in float32;
// float Lambert, Phong and Oren-Nayar pass, and each with a planted fault fails its validator; a
// plugin built against ABI version 1 loads as float64 and --precision declares another; every
// record, and its reproduce line, says the precision it was judged at; the differential check's
// tolerance is the candidate's format's.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_test_support.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

using test::runShadecheck;
using Precision = test::CommandTest;

std::string plugin(const std::string& name) { return std::string(TEST_PLUGIN_DIR) + "/" + name + ".so"; }

std::set<std::string> failedValidators(const Report& report) {
    std::set<std::string> failed;
    for (const auto& r : report.results)
        if (r.verdict == Verdict::Fail || r.verdict == Verdict::Error) failed.insert(r.validator);
    return failed;
}

TEST_F(Precision, AFloatGgxPassesAsFloat32AndFailsAsFloat64) {
    const auto declared = dir_ / "declared.json", asDouble = dir_ / "double.json";
    const ChildOutcome pass = runShadecheck({"validate", "--plugin", plugin("ggx_plugin_float32"), "--json", declared.string()});
    EXPECT_EQ(pass.exitCode, 0) << pass.output << pass.errorOutput;
    const Report report = readJsonReport(declared);
    ASSERT_FALSE(report.results.empty());
    for (const auto& r : report.results) {
        EXPECT_EQ(r.precision, "float32") << r.validator << " " << r.preset;
        EXPECT_EQ(r.reproduce.find("--precision"), std::string::npos) << "declared by the plugin: " << r.reproduce;
    }
    EXPECT_TRUE(failedValidators(report).empty());

    // The same code judged by double's tolerances: its float rounding at grazing angles reads as
    // anisotropy (the finding, 1e-5 and more against 1e-6).
    const ChildOutcome fail = runShadecheck(
        {"validate", "--plugin", plugin("ggx_plugin_float32"), "--precision", "float64", "--json", asDouble.string()});
    EXPECT_EQ(fail.exitCode, 1) << fail.output << fail.errorOutput;
    EXPECT_TRUE(failedValidators(readJsonReport(asDouble)).count("isotropy"));
}

TEST_F(Precision, APlantedAsymmetryIsCaughtInFloat32) {
    const auto json = dir_ / "r.json";
    const ChildOutcome run =
        runShadecheck({"validate", "--plugin", plugin("ggx_plugin_float32_asymmetric"), "--json", json.string()});
    EXPECT_EQ(run.exitCode, 1) << run.output << run.errorOutput;
    EXPECT_EQ(failedValidators(readJsonReport(json)), std::set<std::string>{"reciprocity"});
}

// The differential check allows 64 roundings of the candidate's format per unit of condition: a
// correct GGX in half (Filament's mediump formulation) passes against the double reference at
// half's 64·2⁻¹¹, and fails at float32's 64·2⁻²⁴ (what was applied to every candidate before);
// the same code with α = r instead of r² still fails in half. It also passes every validator.
TEST_F(Precision, TheDifferentialToleranceIsTheCandidatesAndAHalfGgxIsJudgedByIt) {
    const auto against = [&](const std::string& kind, const std::string& json, std::vector<std::string> extra = {}) {
        std::vector<std::string> args = {"validate", "--plugin", plugin("ggx_plugin_" + kind), "--reference",
                                         "cook-torrance-ggx-smith-correlated-schlick", "--map", "alpha=roughness^2",
                                         "--validator", "differential", "--diff-eval-only", "--json", (dir_ / json).string()};
        args.insert(args.end(), extra.begin(), extra.end());
        return runShadecheck(args);
    };
    const ChildOutcome right = against("float16", "right.json");
    EXPECT_EQ(right.exitCode, 0) << right.output << right.errorOutput;
    const Report report = readJsonReport(dir_ / "right.json");
    ASSERT_EQ(report.results.size(), 1u);
    EXPECT_EQ(report.results[0].precision, "float16");
    EXPECT_EQ(report.results[0].threshold, 64.0 * 0x1p-11);
    EXPECT_GT(report.results[0].figure, 64.0 * 0x1p-24) << "a half GGX is not as close as float's tolerance";

    const ChildOutcome atFloatTolerance = against("float16", "tight.json", {"--diff-tolerance", "3.814697265625e-06"});
    EXPECT_EQ(atFloatTolerance.exitCode, 1) << atFloatTolerance.output;

    const ChildOutcome unsquared = against("float16_unsquared", "unsquared.json");
    EXPECT_EQ(unsquared.exitCode, 1) << unsquared.output << unsquared.errorOutput;
    EXPECT_GT(readJsonReport(dir_ / "unsquared.json").results.at(0).figure, 1.0);

    const ChildOutcome suite = runShadecheck({"validate", "--plugin", plugin("ggx_plugin_float16")});
    EXPECT_EQ(suite.exitCode, 0) << suite.output << suite.errorOutput;
}

// Lambert, normalised Phong (with its own sampler) and Oren-Nayar computed in float and in half
// (_Float16): every validator passes; each planted fault, the smallest real one its validator
// exists for, fails that validator in the same precision.
void expectCorrectPassesAndEachFaultIsCaught(const std::filesystem::path& dir, const std::string& build,
                                             const std::string& prefix, const std::string& precision) {
    const auto correct = dir / (build + "-correct.json");
    const ChildOutcome pass = runShadecheck({"validate", "--plugin", plugin(build + "_plugin_correct"), "--json", correct.string()});
    EXPECT_EQ(pass.exitCode, 0) << pass.output << pass.errorOutput;
    const Report report = readJsonReport(correct);
    std::set<std::string> models;
    for (const auto& r : report.results) {
        models.insert(r.model);
        EXPECT_EQ(r.precision, precision) << r.model;
    }
    EXPECT_EQ(models, (std::set<std::string>{prefix + "lambert", prefix + "oren-nayar", prefix + "phong-normalized"}));
    EXPECT_TRUE(failedValidators(report).empty());

    const std::pair<const char*, const char*> faults[] = {{"missing_inv_pi", "energy"},     {"negative_grazing", "finiteness"},
                                                          {"pdf_09", "sampling"},           {"anisotropic", "isotropy"},
                                                          {"asymmetric", "reciprocity"}};
    for (const auto& [fault, validator] : faults) {
        const auto json = dir / (build + "-" + fault + ".json");
        // Only the validator the fault belongs to runs: the correct build has shown the others pass.
        const ChildOutcome run = runShadecheck(
            {"validate", "--plugin", plugin(build + "_plugin_" + fault), "--validator", validator, "--json", json.string()});
        EXPECT_EQ(run.exitCode, 1) << build << " " << fault << ": " << run.output << run.errorOutput;
        EXPECT_EQ(failedValidators(readJsonReport(json)), std::set<std::string>{validator})
            << build << " " << fault << " is not caught by " << validator;
    }
}

TEST_F(Precision, FloatLambertPhongAndOrenNayarPassAndEachPlantedFaultIsCaught) {
    expectCorrectPassesAndEachFaultIsCaught(dir_, "float", "float-", "float32");
}

TEST_F(Precision, HalfLambertPhongAndOrenNayarPassAndEachPlantedFaultIsCaught) {
    expectCorrectPassesAndEachFaultIsCaught(dir_, "half", "half-", "float16");
}

TEST_F(Precision, AVersionOnePluginLoadsAsFloat64AndThePrecisionOptionDeclaresAnother) {
    const auto json = dir_ / "v1.json", declared = dir_ / "v1-float32.json";
    const ChildOutcome run = runShadecheck({"validate", "--plugin", plugin("test_plugin_v1"), "--json", json.string()});
    EXPECT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    for (const auto& r : readJsonReport(json).results) EXPECT_EQ(r.precision, "float64");

    const ChildOutcome again = runShadecheck({"validate", "--plugin", plugin("test_plugin_v1"), "--precision", "float32",
                                              "--validator", "finiteness", "--json", declared.string()});
    EXPECT_EQ(again.exitCode, 0) << again.output << again.errorOutput;
    const Report report = readJsonReport(declared);
    ASSERT_FALSE(report.results.empty());
    for (const auto& r : report.results) {
        EXPECT_EQ(r.precision, "float32");
        EXPECT_NE(r.reproduce.find("--precision float32"), std::string::npos) << r.reproduce;
    }
}

TEST_F(Precision, BuiltInModelsAreJudgedAtTheirFloatInstantiation) {
    const auto json = dir_ / "r.json";
    const ChildOutcome run = runShadecheck({"validate", "--model", "cook-torrance-ggx-smith-correlated-schlick", "--precision",
                                            "float32", "--json", json.string()});
    EXPECT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    const Report report = readJsonReport(json);
    ASSERT_FALSE(report.results.empty());
    for (const auto& r : report.results) {
        EXPECT_EQ(r.precision, "float32");
        EXPECT_NE(r.reproduce.find("--precision float32"), std::string::npos) << r.reproduce;
    }
}

// Shards judged at different precisions are not one run: the merge refuses them, naming both.
TEST_F(Precision, ShardsJudgedAtDifferentPrecisionsDoNotMerge) {
    const auto first = dir_ / "1.json", second = dir_ / "2.json";
    const std::vector<std::string> selection = {"validate", "--model", "lambert", "--validator", "finiteness"};
    std::vector<std::string> a = selection, b = selection;
    a.insert(a.end(), {"--shard", "1/2", "--json", first.string()});
    b.insert(b.end(), {"--shard", "2/2", "--precision", "float32", "--json", second.string()});
    ASSERT_EQ(runShadecheck(a).exitCode, 0);
    ASSERT_EQ(runShadecheck(b).exitCode, 0);
    const ChildOutcome merge =
        runShadecheck({"report", "--merge", first.string(), second.string(), "--out", (dir_ / "merged").string()});
    EXPECT_EQ(merge.exitCode, 2) << merge.output;
    EXPECT_NE(merge.errorOutput.find("was judged at float32, but " + first.string() + " holds results judged at float64"),
              std::string::npos)
        << merge.errorOutput;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "merged"));
}

// float16 is refused, naming the model, for a built-in model that has no binary16 instantiation,
// and judges the models that have one.
TEST_F(Precision, AnUnknownPrecisionOrFloat16WithoutAnInstantiationIsBadUsage) {
    const ChildOutcome unknown = runShadecheck({"validate", "--model", "lambert", "--precision", "float8"});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.errorOutput.find("--precision: 'float8' is not float64, float32 or float16"), std::string::npos)
        << unknown.errorOutput;
    const ChildOutcome half = runShadecheck({"validate", "--model", "ward", "--precision", "float16"});
    EXPECT_EQ(half.exitCode, 2);
    EXPECT_NE(half.errorOutput.find("no float16 instantiation (ward)"), std::string::npos) << half.errorOutput;
    const ChildOutcome lambert = runShadecheck({"validate", "--model", "lambert", "--preset", "typical", "--precision", "float16"});
    EXPECT_EQ(lambert.exitCode, 0) << lambert.output << lambert.errorOutput;
    EXPECT_NE(lambert.output.find("[float16]"), std::string::npos) << lambert.output;
}

}  // namespace
}  // namespace shadecheck
