// `shadecheck bench` end to end: the trade runner spawned through the command, its JSON combined
// and written, and bad usage answered with exit code 2 and a message naming what is missing.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

struct CommandRun {
    int exitCode = -1;
    std::string output;
};

CommandRun runShadecheck(const std::string& arguments) {
    std::string command = std::string(SHADECHECK_EXE) + " " + arguments + " 2>&1";
    CommandRun r;
    FILE* pipe = popen(command.c_str(), "r");
    char buffer[4096];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.output.append(buffer, n);
    int status = pclose(pipe);
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

TEST(BenchCommand, RunsTheTradeRunnerAndWritesItsAxesIntoTheCombinedJson) {
    fs::path json = fs::temp_directory_path() / ("shadecheck-bench-test-" + std::to_string(::getpid()) + ".json");
    CommandRun r = runShadecheck("bench --trade --quick --filter pow --bench-dir " + std::string(TRADE_DIR) + " --json " + json.string());
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("| polypow35 |"), std::string::npos) << "the trade table on stdout:\n" << r.output;
    std::ifstream in(json);
    nlohmann::json j = nlohmann::json::parse(in);
    fs::remove(json);
    EXPECT_EQ(j["schema"], "shadecheck-bench");
    EXPECT_TRUE(j["suites"].empty()) << "--trade alone runs no suite";
    ASSERT_TRUE(j["trade"].is_object());
    ASSERT_EQ(j["trade"]["axes"].size(), 1u) << "--filter pow selects the pow axis only";
    EXPECT_EQ(j["trade"]["axes"][0]["name"], "pow");
    EXPECT_EQ(j["trade"]["axes"][0]["variants"].size(), 4u);
}

TEST(BenchCommand, AMissingExecutableIsBadUsageNamingIt) {
    CommandRun r = runShadecheck("bench --bench-dir /nonexistent-shadecheck-dir");
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("shadecheck_bench"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("/nonexistent-shadecheck-dir"), std::string::npos) << r.output;
    EXPECT_EQ(runShadecheck("bench --no-such-option").exitCode, 2);
}

TEST(BenchCommand, AllPlansTheTimedToolsAndTheValidatorSuiteBeforeRunningAnything) {
    // Every executable of --all is looked up before any runs: in an empty folder the first missing
    // one is named, and with only the suites present, the timed tools are what is missing.
    const std::string dir = "/tmp/shadecheck-bench-plan-" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    for (const char* present : {"shadecheck_bench", "shadecheck_bench_batch",
                                "shadecheck_bench_measured", "shadecheck_bench_validators", "shadecheck_trade"})
        std::filesystem::copy_file("/bin/true", dir + "/" + present);
    CommandRun r = runShadecheck("bench --all --bench-dir " + dir);
    std::filesystem::remove_all(dir);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find("'shadecheck_bench_render'"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("== shadecheck_bench"), std::string::npos) << "nothing runs before the plan is complete";
}

TEST(BenchCommand, HelpShowsAnExample) {
    CommandRun r = runShadecheck("bench --help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.output.find("Example"), std::string::npos) << r.output;
}

}  // namespace
