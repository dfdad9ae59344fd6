// `shadecheck validate --reference/--map/--reference-table/--reference-values` as a user runs it:
// a plugin that is right passes (exit 0), a wrong-but-valid one fails (exit 1), a bad map or file
// is bad input (exit 2) with a message naming the text, the column, the parameter or the JSON path.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/cli_test_support.h"
#include "plugin/isolated_process.h"
#include "report/reference_values_file.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test::runShadecheck;

std::string ggx(const char* kind) { return std::string(TEST_PLUGIN_DIR) + "/ggx_plugin_" + kind + ".so"; }

const char* kGgx = "cook-torrance-ggx-smith-correlated-schlick";

// The plugins sample nothing themselves (shadecheck samples the cosine-weighted hemisphere for
// them), so they are compared by eval only.
std::vector<std::string> againstGgx(const char* kind, const char* map) {
    return {"validate", "--plugin", ggx(kind), "--reference", kGgx, "--map", map, "--validator", "differential",
            "--diff-eval-only"};
}

class DifferentialCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadecheck-diff-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(DifferentialCli, PluginWithTheRightConventionPasses) {
    auto args = againstGgx("right", "alpha=roughness^2");
    args.insert(args.end(), {"--json", (dir_ / "r.json").string()});
    ChildOutcome out = runShadecheck(args);
    EXPECT_EQ(out.exitCode, 0) << out.output << out.errorOutput;
    EXPECT_NE(out.output.find("PASS  differential  ggx-plugin/sweep"), std::string::npos) << out.output;
    EXPECT_NE(out.output.find("--reference cook-torrance-ggx-smith-correlated-schlick --map 'alpha=roughness^2'"),
              std::string::npos) << out.output;
    std::ifstream json(dir_ / "r.json");
    std::stringstream text;
    text << json.rdbuf();
    EXPECT_NE(text.str().find("\"differential\""), std::string::npos);
}

TEST_F(DifferentialCli, WrongButValidPluginsFail) {
    ChildOutcome unsquared = runShadecheck(againstGgx("unsquared", "alpha=roughness^2"));
    EXPECT_EQ(unsquared.exitCode, 1) << unsquared.output << unsquared.errorOutput;
    EXPECT_NE(unsquared.output.find("FAIL  differential  ggx-plugin/sweep"), std::string::npos) << unsquared.output;
    ChildOutcome schlick4 = runShadecheck(againstGgx("schlick4", "alpha=roughness^2"));
    EXPECT_EQ(schlick4.exitCode, 1) << schlick4.output << schlick4.errorOutput;
    // That the property validators pass these plugins is differential_cli_full_test.cpp's (a
    // second each); validators/differential_test.cpp shows it for the C++ variants.
}

TEST_F(DifferentialCli, BadMapsAreBadInput) {
    ChildOutcome syntax = runShadecheck(againstGgx("right", "alpha=roughness^^2"));
    EXPECT_EQ(syntax.exitCode, 2);
    EXPECT_NE(syntax.errorOutput.find("--map 'alpha=roughness^^2': column 17"), std::string::npos) << syntax.errorOutput;
    ChildOutcome name = runShadecheck(againstGgx("right", "alpha=rough^2"));
    EXPECT_EQ(name.exitCode, 2);
    EXPECT_NE(name.errorOutput.find("'rough' is not a parameter of the candidate model (it has: roughness, f0)"),
              std::string::npos) << name.errorOutput;
    ChildOutcome range = runShadecheck(againstGgx("right", "alpha=roughness*2"));
    EXPECT_EQ(range.exitCode, 2);
    EXPECT_NE(range.errorOutput.find("reference parameter 'alpha' = 2 is outside its range"), std::string::npos)
        << range.errorOutput;
    ChildOutcome unknown = runShadecheck({"validate", "--model", "lambert", "--reference", "ggx"});
    EXPECT_EQ(unknown.exitCode, 2);
    EXPECT_NE(unknown.errorOutput.find("--reference: no built-in model is named 'ggx'"), std::string::npos);
}

TEST_F(DifferentialCli, BuiltinCandidateAgainstABuiltinReference) {
    ChildOutcome same = runShadecheck({"validate", "--model", kGgx, "--reference", kGgx, "--validator", "differential"});
    EXPECT_EQ(same.exitCode, 0) << same.output << same.errorOutput;
    ChildOutcome beckmann = runShadecheck({"validate", "--model", "cook-torrance-beckmann-smith-correlated-schlick",
                                        "--preset", "typical", "--reference", kGgx, "--validator", "differential"});
    EXPECT_EQ(beckmann.exitCode, 1) << beckmann.output << beckmann.errorOutput;
}

TEST_F(DifferentialCli, PinnedReferenceValuesCatchAChangedShader) {
    const fs::path pinned = dir_ / "pinned.json";
    ChildOutcome write = runShadecheck({"validate", "--plugin", ggx("right"), "--write-reference-values", pinned.string(),
                                     "--pin-count", "16"});
    ASSERT_EQ(write.exitCode, 0) << write.output << write.errorOutput;
    ASSERT_TRUE(fs::exists(pinned));
    // --pin-count 16: 16 records per preset of the plugin.
    const std::size_t records = readReferenceValues(pinned).size();
    EXPECT_EQ(records % 16, 0u) << records;
    EXPECT_GT(records, 0u);
    EXPECT_LT(records, 16u * 10u);
    std::vector<std::string> check = {"validate", "--plugin", ggx("right"), "--reference-values", pinned.string(),
                                      "--validator", "differential"};
    ChildOutcome same = runShadecheck(check);
    EXPECT_EQ(same.exitCode, 0) << same.output << same.errorOutput;
    check[2] = ggx("schlick4");  // the same model name, a changed formula
    ChildOutcome changed = runShadecheck(check);
    EXPECT_EQ(changed.exitCode, 1) << changed.output << changed.errorOutput;
    EXPECT_NE(changed.output.find("FAIL  differential  ggx-plugin/pinned-values"), std::string::npos) << changed.output;
}

TEST_F(DifferentialCli, MalformedReferenceValuesNameTheFileAndThePath) {
    const fs::path bad = dir_ / "bad.json";
    std::ofstream(bad) << R"({"format": "shadecheck-reference-values", "version": 1, "records": [
        {"model": "lambert", "wi": [0, 0, 1], "wo": [0, 0, 1], "value": [0.25, 0.25, 0.25]},
        {"model": "lambert", "wi": [0, "up", 1], "wo": [0, 0, 1], "value": [0.25, 0.25, 0.25]}]})";
    ChildOutcome out = runShadecheck({"validate", "--model", "lambert", "--reference-values", bad.string(), "--validator",
                                   "differential"});
    EXPECT_EQ(out.exitCode, 2);
    EXPECT_NE(out.errorOutput.find(bad.string() + ": /records/1/wi/1: expected a number, got \"up\""),
              std::string::npos) << out.errorOutput;
    std::ofstream(bad, std::ios::trunc) << R"({"format": "shadecheck-reference-values", "version": 1, "records": [
        {"model": "lambert", "parameters": {"kd": 2}, "wi": [0, 0, 1], "wo": [0, 0, 1], "value": [1, 1, 1]}]})";
    ChildOutcome range = runShadecheck({"validate", "--model", "lambert", "--reference-values", bad.string(), "--validator",
                                     "differential"});
    EXPECT_EQ(range.exitCode, 2);
    EXPECT_NE(range.errorOutput.find("/records/0: parameter 'kd' channel r = 2 is outside its range"),
              std::string::npos) << range.errorOutput;
}

}  // namespace
}  // namespace shadecheck
