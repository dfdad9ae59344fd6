#include "bench/povray_statistics.h"

#include <gtest/gtest.h>

#include <string>

namespace shadecheck::bench {
namespace {

// The end of POV-Ray 3.7.0.10's +GA output for a 1024×1024 render, progress lines ending in '\r'
// as it prints them.
const std::string kOutput =
    "Parsing 6177K tokens\rParsing 11076K tokens\r\n"
    "Parser Time\n"
    "  Parse Time:       0 hours  0 minutes  6 seconds (6.574 seconds)\n"
    "              using 1 thread(s) with 1.177 CPU-seconds total\n"
    "  Bounding Time:    0 hours  0 minutes  0 seconds (0.000 seconds)\n"
    "              using 1 thread(s) with 0.000 CPU-seconds total\n"
    "Render Time:\n"
    "  Photon Time:      No photons\n"
    "  Radiosity Time:   No radiosity\n"
    "  Trace Time:       0 hours  0 minutes  1 seconds (1.909 seconds)\r\n"
    "              using 2 thread(s) with 3.810 CPU-seconds total\n"
    "POV-Ray finished\n";

TEST(PovrayStatistics, ReadsEachPhaseWallCpuAndThreads) {
    const PovrayStatistics s = parsePovrayStatistics(kOutput);
    ASSERT_TRUE(s.parse && s.bounding && s.trace);
    EXPECT_DOUBLE_EQ(s.parse->wallSeconds, 6.574);
    EXPECT_DOUBLE_EQ(s.parse->cpuSeconds, 1.177);
    EXPECT_EQ(s.parse->threads, 1);
    EXPECT_DOUBLE_EQ(s.trace->wallSeconds, 1.909);
    EXPECT_DOUBLE_EQ(s.trace->cpuSeconds, 3.81);
    EXPECT_EQ(s.trace->threads, 2);
    EXPECT_DOUBLE_EQ(s.bounding->wallSeconds, 0.0);
}

TEST(PovrayStatistics, AbsentPhasesStayEmpty) {
    const PovrayStatistics s = parsePovrayStatistics("POV-Ray finished\n  Photon Time:      No photons\n");
    EXPECT_FALSE(s.parse.has_value());
    EXPECT_FALSE(s.trace.has_value());
}

}  // namespace
}  // namespace shadecheck::bench
