#include "report/markdown_report.h"

#include <gtest/gtest.h>

#include "report/test_report.h"

namespace shadecheck {
namespace {

TEST(MarkdownReport, SummarisesCountsTableAndFailures) {
    std::string md = toMarkdown(testing::sampleReport());
    EXPECT_NE(md.find("# shadecheck: verdicts failed"), std::string::npos);
    EXPECT_NE(md.find("1 pass, 1 expected failures, 1 unexpected passes, 1 failures, 1 errors"), std::string::npos);
    EXPECT_NE(md.find("| phong-lecture |"), std::string::npos);
    EXPECT_NE(md.find("xfail"), std::string::npos);
    EXPECT_NE(md.find("## Failures"), std::string::npos);
    EXPECT_NE(md.find("`shadecheck validate --model broken<&> --preset typical --validator energy`"), std::string::npos);
    EXPECT_NE(md.find("plugin crashed: SIGSEGV"), std::string::npos);
    EXPECT_NE(md.find("Test CPU (2 threads; instruction set avx2, the CPU allows avx512)"), std::string::npos);
}

TEST(MarkdownReport, AllGoodSaysSo) {
    Report report = testing::sampleReport();
    report.results.resize(2);
    EXPECT_NE(toMarkdown(report).find("# shadecheck: all verdicts as expected"), std::string::npos);
    EXPECT_EQ(toMarkdown(report).find("## Failures"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
