// The shadecheck command as a user runs it: exit codes, messages, reports, plugins that crash or
// hang, and a sharded run giving exactly the verdicts of the whole run.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "cli/cli_test_support.h"
#include "plugin/isolated_process.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using test::runShadecheck;

std::string plugin(const char* kind) { return std::string(TEST_PLUGIN_DIR) + "/test_plugin_" + kind + ".so"; }

class Cli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadecheck-cli-" + std::to_string(::getpid()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

TEST_F(Cli, AllVerdictsAsExpectedExitsZero) {
    ChildOutcome out = runShadecheck({"validate", "--model", "lambert", "--preset", "white"});
    EXPECT_EQ(out.exitCode, 0) << out.output << out.errorOutput;
    EXPECT_NE(out.output.find("PASS  furnace  lambert/white"), std::string::npos) << out.output;
    EXPECT_NE(out.output.find("reproduce: shadecheck validate --model lambert --preset white --validator furnace"),
              std::string::npos);
}

TEST_F(Cli, BadInputExitsTwoAndNamesTheValue) {
    ChildOutcome model = runShadecheck({"validate", "--model", "no-such-model"});
    EXPECT_EQ(model.exitCode, 2);
    EXPECT_NE(model.errorOutput.find("no built-in model is named 'no-such-model'"), std::string::npos) << model.errorOutput;
    ChildOutcome tier = runShadecheck({"validate", "--model", "lambert", "--tier", "medium"});
    EXPECT_EQ(tier.exitCode, 2);
    EXPECT_NE(tier.errorOutput.find("unknown tier 'medium'"), std::string::npos);
    ChildOutcome shard = runShadecheck({"validate", "--model", "lambert", "--shard", "5/4"});
    EXPECT_EQ(shard.exitCode, 2);
    EXPECT_NE(shard.errorOutput.find("'5/4' is not i/n"), std::string::npos);
    EXPECT_EQ(runShadecheck({"validate", "--no-such-flag"}).exitCode, 2);
    ChildOutcome missing = runShadecheck({"validate", "--plugin", plugin("no_symbol")});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.errorOutput.find("missing symbol 'shadecheck_plugin'"), std::string::npos) << missing.errorOutput;
}

TEST_F(Cli, AFailedVerdictExitsOneAndTheReportsSayWhy) {
    fs::path json = dir_ / "r.json", junit = dir_ / "r.xml", md = dir_ / "r.md";
    ChildOutcome out = runShadecheck({"validate", "--plugin", plugin("nan"), "--preset", "typical", "--json", json.string(),
                                   "--junit", junit.string(), "--markdown", md.string()});
    EXPECT_EQ(out.exitCode, 1) << out.output << out.errorOutput;
    Report report = readJsonReport(json);
    bool finitenessFailed = false;
    for (const auto& r : report.results) finitenessFailed |= r.validator == "finiteness" && r.verdict == Verdict::Fail;
    EXPECT_TRUE(finitenessFailed);
    EXPECT_TRUE(fs::exists(junit));
    EXPECT_TRUE(fs::exists(md));
}

TEST_F(Cli, ACrashingOrHangingPluginFailsItsCasesAndTheRunGoesOn) {
    fs::path json = dir_ / "crash.json";
    ChildOutcome crash = runShadecheck({"validate", "--plugin", plugin("segfault"), "--preset", "typical", "--json", json.string()});
    EXPECT_EQ(crash.exitCode, 1) << crash.errorOutput;
    Report report = readJsonReport(json);
    EXPECT_EQ(report.results.size(), 7u) << "every validator has a verdict, the crashed ones included";
    int crashed = 0;
    for (const auto& r : report.results) {
        if (r.message.find("killed by SIGSEGV") == std::string::npos) continue;
        ++crashed;
        EXPECT_EQ(r.verdict, Verdict::Fail);
        EXPECT_NE(r.worst.what.find("eval(wi=("), std::string::npos) << r.worst.what;
    }
    EXPECT_GE(crashed, 1);
    ChildOutcome hang = runShadecheck({"validate", "--plugin", plugin("hang"), "--preset", "typical", "--validator",
                                    "reciprocity", "--plugin-timeout", "2"});
    EXPECT_EQ(hang.exitCode, 1);
    EXPECT_NE(hang.output.find("did not finish within the time limit"), std::string::npos) << hang.output;
    ChildOutcome overflow = runShadecheck({"validate", "--plugin", plugin("stack_overflow"), "--preset", "typical",
                                        "--validator", "energy"});
    EXPECT_EQ(overflow.exitCode, 1);
    EXPECT_NE(overflow.output.find("SIGSEGV"), std::string::npos) << overflow.output;
    ChildOutcome good = runShadecheck({"validate", "--plugin", plugin("good")});
    EXPECT_EQ(good.exitCode, 0) << good.output;
    // A crash inside a batch call is named by the batch and its first pair.
    ChildOutcome batch = runShadecheck({"validate", "--plugin", plugin("batch_segfault"), "--preset", "typical",
                                        "--validator", "reciprocity"});
    EXPECT_EQ(batch.exitCode, 1);
    EXPECT_NE(batch.output.find("killed by SIGSEGV"), std::string::npos) << batch.output;
    EXPECT_NE(batch.output.find("eval_batch("), std::string::npos) << batch.output;
    ChildOutcome batchGood = runShadecheck({"validate", "--plugin", plugin("batch")});
    EXPECT_EQ(batchGood.exitCode, 0) << batchGood.output;
}

std::map<std::string, std::pair<Verdict, double>> verdicts(const Report& report) {
    std::map<std::string, std::pair<Verdict, double>> out;
    for (const auto& r : report.results) out[r.model + "/" + r.preset + "/" + r.validator] = {r.verdict, r.figure};
    return out;
}

// Four shards in parallel processes, merged, give exactly the unsharded verdicts and figures.
TEST_F(Cli, FourShardsGiveExactlyTheVerdictsOfOneRun) {
    std::vector<std::string> selection = {"validate", "--model", "phong-normalized"};
    auto whole = selection;
    whole.insert(whole.end(), {"--json", (dir_ / "whole.json").string()});
    ASSERT_EQ(runShadecheck(whole).exitCode, 0);
    std::vector<std::thread> shards;
    std::vector<int> codes(4, -1);
    for (int i = 0; i < 4; ++i)
        shards.emplace_back([&, i] {
            auto args = selection;
            args.insert(args.end(), {"--shard", std::to_string(i + 1) + "/4", "--json", (dir_ / ("shard" + std::to_string(i) + ".json")).string()});
            codes[static_cast<std::size_t>(i)] = runShadecheck(args).exitCode;
        });
    for (auto& t : shards) t.join();
    std::map<std::string, std::pair<Verdict, double>> merged;
    std::size_t total = 0;
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(codes[static_cast<std::size_t>(i)], 0);
        Report part = readJsonReport(dir_ / ("shard" + std::to_string(i) + ".json"));
        EXPECT_EQ(part.meta.shard, std::to_string(i + 1) + "/4");
        total += part.results.size();
        for (auto& [key, value] : verdicts(part)) EXPECT_TRUE(merged.emplace(key, value).second) << key << " twice";
    }
    auto expected = verdicts(readJsonReport(dir_ / "whole.json"));
    EXPECT_EQ(total, expected.size());
    EXPECT_EQ(merged, expected);
    // GoogleTest's sharding variables select the same split.
    ::setenv("GTEST_TOTAL_SHARDS", "4", 1);
    ::setenv("GTEST_SHARD_INDEX", "2", 1);
    auto viaEnv = selection;
    viaEnv.insert(viaEnv.end(), {"--json", (dir_ / "env.json").string()});
    EXPECT_EQ(runShadecheck(viaEnv).exitCode, 0);
    ::unsetenv("GTEST_TOTAL_SHARDS");
    ::unsetenv("GTEST_SHARD_INDEX");
    EXPECT_EQ(verdicts(readJsonReport(dir_ / "env.json")), verdicts(readJsonReport(dir_ / "shard2.json")));

    // `report --merge` gives one report with the same verdicts, and checks the shards.
    auto shardFile = [&](int i) { return (dir_ / ("shard" + std::to_string(i) + ".json")).string(); };
    ChildOutcome mergeRun = runShadecheck({"report", "--merge", shardFile(2), shardFile(0), shardFile(3), shardFile(1), "--out",
                                      (dir_ / "merged").string()});
    ASSERT_EQ(mergeRun.exitCode, 0) << mergeRun.errorOutput;
    EXPECT_EQ(verdicts(readJsonReport(dir_ / "merged" / "report.json")), expected);
    EXPECT_TRUE(fs::exists(dir_ / "merged" / "junit.xml"));
    EXPECT_TRUE(fs::exists(dir_ / "merged" / "index.html"));

    ChildOutcome missing = runShadecheck({"report", "--merge", shardFile(0), shardFile(1), shardFile(2), "--out", (dir_ / "m2").string()});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.errorOutput.find("shard 4/4 is missing"), std::string::npos) << missing.errorOutput;
    ChildOutcome twice = runShadecheck({"report", "--merge", shardFile(0), shardFile(0), "--out", (dir_ / "m3").string()});
    EXPECT_EQ(twice.exitCode, 2);
    EXPECT_NE(twice.errorOutput.find("was already given by"), std::string::npos) << twice.errorOutput;
    // A shard from another commit: the suites may differ, so the merge refuses.
    std::ifstream in(shardFile(3));
    nlohmann::json other = nlohmann::json::parse(in);
    ASSERT_TRUE(other["build"]["commit"].is_string());
    other["build"]["commit"] = other["build"]["commit"].get<std::string>() + "x";
    std::ofstream(dir_ / "other.json") << other.dump(1);
    ChildOutcome mixed = runShadecheck({"report", "--merge", shardFile(0), shardFile(1), shardFile(2),
                                     (dir_ / "other.json").string(), "--out", (dir_ / "m4").string()});
    EXPECT_EQ(mixed.exitCode, 2);
    EXPECT_NE(mixed.errorOutput.find("commit"), std::string::npos) << mixed.errorOutput;
    EXPECT_FALSE(fs::exists(dir_ / "m4")) << "nothing is written from a refused merge";

    // Shards edited after the run, each kept self-consistent where that is possible, do not merge.
    auto edited = [&](const std::string& name, const std::function<void(nlohmann::json&)>& edit) {
        std::ifstream original(shardFile(1));
        nlohmann::json shard = nlohmann::json::parse(original);
        edit(shard);
        const fs::path file = dir_ / (name + ".json");
        std::ofstream(file) << shard.dump(1);
        return runShadecheck({"report", "--merge", shardFile(0), file.string(), shardFile(2), shardFile(3), "--out",
                              (dir_ / ("merged-" + name)).string()});
    };
    auto expectRefused = [&](const ChildOutcome& run, const std::string& why) {
        EXPECT_EQ(run.exitCode, 2) << run.errorOutput;
        EXPECT_NE(run.errorOutput.find(why), std::string::npos) << run.errorOutput;
    };
    expectRefused(edited("verdict",
                         [](nlohmann::json& j) {
                             j["results"][0]["verdict"] = "XFAIL";  // a claimed property, holds: only PASS follows
                             j["summary"]["pass"] = j["summary"]["pass"].get<int>() - 1;
                             j["summary"]["expectedFailure"] = j["summary"]["expectedFailure"].get<int>() + 1;
                         }),
                  "does not follow from claimed = true, holds = true");
    expectRefused(edited("summary", [](nlohmann::json& j) { j["summary"]["fail"] = 8; }),
                  "/summary/fail: says 8, but the results hold 0");
    expectRefused(edited("removed",
                         [](nlohmann::json& j) {
                             j["results"].erase(0);
                             j["summary"]["total"] = j["summary"]["total"].get<int>() - 1;
                             j["summary"]["pass"] = j["summary"]["pass"].get<int>() - 1;
                         }),
                  "(a shard was emptied or results were removed)");
    expectRefused(edited("emptied",
                         [](nlohmann::json& j) {
                             j["results"] = nlohmann::json::array();
                             for (auto& [key, value] : j["summary"].items()) value = 0;
                         }),
                  "(a shard was emptied or results were removed)");
    expectRefused(edited("other-selection",
                         [](nlohmann::json& j) { j["enumeration"]["digest"] = "0123456789abcdef"; }),
                  "enumeration '0123456789abcdef' differs");
    expectRefused(edited("unrecorded", [](nlohmann::json& j) { j.erase("enumeration"); }),
                  "does not record the enumeration it belongs to");
    // One record replaced by a case of another model: the counts agree, the cases do not.
    expectRefused(edited("replaced", [](nlohmann::json& j) { j["results"][0]["model"] = "lambert"; }),
                  "but not the ones of the run they belong to");
}

}  // namespace
}  // namespace shadecheck
