// Selecting cases by tag, and --jobs: the same verdicts at any thread count.
#include <gtest/gtest.h>

#include <map>

#include "cli/cli_test_support.h"
#include "models/registry.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

using test::runShadecheck;
using Selection = test::CommandTest;

TEST_F(Selection, ATagSelectsExactlyTheModelsCarryingIt) {
    const auto json = dir_ / "delta.json";
    ChildOutcome run = runShadecheck({"validate", "--tag", "delta", "--validator", "finiteness", "--json", json.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output << run.errorOutput;
    std::map<std::string, int> expected, seen;
    for (const auto& m : builtinModels()) {
        if (std::find(m.info.tags.begin(), m.info.tags.end(), "delta") != m.info.tags.end())
            expected[m.info.name] = static_cast<int>(m.presets.size());
    }
    ASSERT_FALSE(expected.empty());
    for (const auto& r : readJsonReport(json).results) ++seen[r.model];
    EXPECT_EQ(seen, expected);
}

TEST_F(Selection, AnUnknownTagIsBadInputNamingTheKnownTags) {
    ChildOutcome run = runShadecheck({"validate", "--tag", "no-such-tag"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.errorOutput.find("no built-in model carries the tag 'no-such-tag'"), std::string::npos) << run.errorOutput;
    EXPECT_NE(run.errorOutput.find("microfacet"), std::string::npos) << run.errorOutput;
    ChildOutcome both = runShadecheck({"validate", "--model", "lambert", "--tag", "microfacet"});
    EXPECT_EQ(both.exitCode, 2);
    EXPECT_NE(both.errorOutput.find("no model 'lambert' carries the tag 'microfacet'"), std::string::npos) << both.errorOutput;
}

TEST_F(Selection, OneJobGivesTheVerdictsAndFiguresOfMany) {
    const auto one = dir_ / "one.json", two = dir_ / "two.json";
    for (const auto& [jobs, file] : {std::pair{"1", one}, std::pair{"2", two}}) {
        ChildOutcome run = runShadecheck({"validate", "--model", "oren-nayar", "--jobs", jobs, "--json", file.string()});
        ASSERT_EQ(run.exitCode, 0) << run.errorOutput;
    }
    const auto a = readJsonReport(one).results, b = readJsonReport(two).results;
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].verdict, b[i].verdict) << a[i].reproduce;
        EXPECT_EQ(a[i].figure, b[i].figure) << a[i].reproduce;
    }
    ChildOutcome zero = runShadecheck({"validate", "--model", "lambert", "--jobs", "0"});
    EXPECT_EQ(zero.exitCode, 2);
    EXPECT_NE(zero.errorOutput.find("--jobs"), std::string::npos) << zero.errorOutput;
}

}  // namespace
}  // namespace shadecheck
