#include "report/json_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/test_report.h"

namespace shadecheck {
namespace {

TEST(JsonReport, RoundTripsEveryField) {
    Report original = testing::sampleReport();
    Report back = parseJsonReport(toJsonText(original), "memory");
    EXPECT_EQ(back.meta.tier, "quick");
    EXPECT_EQ(back.meta.seed, 7u);
    EXPECT_EQ(back.meta.build.commit, "abc123");
    EXPECT_EQ(back.meta.machine.hardwareThreads, 2u);
    EXPECT_EQ(back.meta.machine.isa, "avx2");
    EXPECT_EQ(back.meta.machine.nativeIsa, "avx512");
    ASSERT_EQ(back.results.size(), original.results.size());
    for (std::size_t i = 0; i < original.results.size(); ++i) {
        const auto& a = original.results[i];
        const auto& b = back.results[i];
        EXPECT_EQ(a.model, b.model);
        EXPECT_EQ(a.verdict, b.verdict);
        EXPECT_EQ(a.claimed, b.claimed);
        EXPECT_EQ(a.holds, b.holds);
        EXPECT_EQ(a.worst.what, b.worst.what);
        EXPECT_EQ(a.worst.wo.x, b.worst.wo.x);
        EXPECT_EQ(a.reproduce, b.reproduce);
        EXPECT_EQ(a.curves.size(), b.curves.size());
        EXPECT_EQ(a.runs.size(), b.runs.size());
        if (std::isnan(a.figure)) EXPECT_TRUE(std::isnan(b.figure));
        else EXPECT_EQ(a.figure, b.figure);
    }
    const Curve& c = back.results.back().curves.at(0);
    EXPECT_EQ(c.y.at(2), HUGE_VAL) << "non-finite values survive as strings";
    EXPECT_EQ(c.upper.at(1), 1.0);
    EXPECT_EQ(back.results.back().measures.at(0).value, 1.5);
}

TEST(JsonReport, CarriesASummaryAndTheSchemaVersion) {
    std::string text = toJsonText(testing::sampleReport());
    EXPECT_NE(text.find("\"schemaVersion\": 1"), std::string::npos);
    EXPECT_NE(text.find("\"fail\": 1"), std::string::npos);
    EXPECT_NE(text.find("\"total\": 5"), std::string::npos);
}

TEST(JsonReport, ReportsWithoutTheInstructionSetStayReadable) {
    nlohmann::ordered_json older = nlohmann::ordered_json::parse(toJsonText(testing::sampleReport()));
    ASSERT_EQ(older["machine"].erase("isa"), 1u);
    ASSERT_EQ(older["machine"].erase("nativeIsa"), 1u);
    Report back = parseJsonReport(older.dump(), "older.json");
    EXPECT_EQ(back.meta.machine.isa, "");
    EXPECT_EQ(back.meta.machine.cpu, "Test CPU");
}

TEST(JsonReport, NonFiniteDirectionsSurviveTheWorkerLine) {
    ValidationResult r = testing::sampleReport().results.front();
    r.worst.wi = {std::nan(""), HUGE_VAL, -HUGE_VAL};
    const ValidationResult back = parseResultJsonLine(resultToJsonLine(r), "worker");
    EXPECT_TRUE(std::isnan(back.worst.wi.x));
    EXPECT_EQ(back.worst.wi.y, HUGE_VAL);
    EXPECT_EQ(back.worst.wi.z, -HUGE_VAL);
}

void expectError(const std::string& text, const std::string& fragment) {
    try {
        parseJsonReport(text, "shard-2.json");
        ADD_FAILURE() << "accepted: " << text.substr(0, 80);
    } catch (const ReportFormatError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(JsonReport, MalformedReportsNameTheFileAndThePath) {
    std::string good = toJsonText(testing::sampleReport());
    expectError("{not json", "shard-2.json: not valid JSON");
    expectError(R"({"schema": "other"})", "shard-2.json: /schema: not a shadecheck report");
    std::string wrongVersion = good;
    wrongVersion.replace(wrongVersion.find("\"schemaVersion\": 1"), 18, "\"schemaVersion\": 9");
    expectError(wrongVersion, "/schemaVersion: schema version 9 is not the supported version 1");
    std::string badVerdict = good;
    std::string passField = std::string("\"verdict\": \"") + toString(Verdict::Pass) + "\"";
    badVerdict.replace(badVerdict.find(passField), passField.size(), "\"verdict\": \"maybe\"");
    expectError(badVerdict, "/results/0/verdict: unknown verdict 'maybe'");
    std::string badSeed = good;
    badSeed.replace(badSeed.find("\"seed\": 42"), 10, "\"seed\": -4");
    expectError(badSeed, "/results/0/seed: expected a non-negative integer, got -4");
}

TEST(JsonReport, TruncatedEmptyOrMistypedReportsNameTheByteOffsetOrThePathAndValue) {
    const std::string good = toJsonText(testing::sampleReport());
    // Cut inside the first result: the parser stops at the end of the text (offset = its size).
    const std::string cut = good.substr(0, good.find("\"verdict\"") + 5);
    expectError(cut, "shard-2.json: not valid JSON at byte " + std::to_string(cut.size()) + " of " +
                         std::to_string(cut.size()) + " (the file ends early: truncated?)");
    expectError("", "shard-2.json: not valid JSON: the file is empty");
    expectError(" \n", "shard-2.json: not valid JSON: the file is empty");
    // The second comma is where no value may follow: its offset, counted from 0.
    const std::string doubled = "{\"schema\": \"shadecheck-report\",,}";
    expectError(doubled, "shard-2.json: not valid JSON at byte " + std::to_string(doubled.find(",,") + 1) + " of " +
                             std::to_string(doubled.size()) + ": parse error at line 1, column ");
    std::string mistyped = good;
    mistyped.replace(mistyped.find("\"claimed\": "), 11, "\"claimed\": \"yes\", \"x\":");
    expectError(mistyped, "shard-2.json: /results/0/claimed: expected true or false, got \"yes\"");
}

}  // namespace
}  // namespace shadecheck

namespace shadecheck {
namespace {

TEST(JsonReport, ThePrecisionOfEachRecordRoundTripsAndAnUnknownOneIsRefused) {
    Report report = testing::sampleReport();
    report.results.front().precision = "float32";
    const std::string text = toJsonText(report);
    EXPECT_EQ(parseJsonReport(text, "r.json").results.front().precision, "float32");
    std::string unknown = text;
    unknown.replace(unknown.find("\"float32\""), 9, "\"float8\"");
    expectError(unknown, "/results/0/precision: unknown precision 'float8' (float64, float32 or float16)");
    // A record written before precisions were declared was judged at float64.
    std::string older = toJsonText(testing::sampleReport());
    const std::string field = "\"precision\": \"float64\",";
    int removed = 0;
    for (std::size_t at; (at = older.find(field)) != std::string::npos; ++removed) older.erase(at, field.size());
    EXPECT_EQ(removed, static_cast<int>(testing::sampleReport().results.size()));
    for (const auto& r : parseJsonReport(older, "old.json").results) EXPECT_EQ(r.precision, "float64");
}

}  // namespace
}  // namespace shadecheck
