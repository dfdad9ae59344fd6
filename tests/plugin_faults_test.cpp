// Each way a user's plugin can fail (crash, abort, hang, stack overflow, NaN everywhere, garbage)
// gives its cases a failed verdict that names the cause, while the run goes on to its last case
// and writes every report; and a plugin that exits early, prints or forks loses no verdict and
// leaves nothing running.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <thread>
#include <vector>
#include <string>

#include "plugin/isolated_process.h"
#include "report/json_report.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct Fault {
    std::string kind;   // test_plugin_<kind>.so (plugin/tests/test_plugin.c)
    std::string cause;  // what each failed verdict's message must say
};

void PrintTo(const Fault& f, std::ostream* out) { *out << f.kind; }

class PluginFaults : public ::testing::TestWithParam<Fault> {};

TEST_P(PluginFaults, FailTheCasesWithTheCauseAndTheRunWritesEveryReport) {
    const Fault& f = GetParam();
    const fs::path dir = fs::temp_directory_path() / ("shadecheck-fault-" + std::to_string(::getpid()) + "-" + f.kind);
    fs::remove_all(dir);
    fs::create_directories(dir);
    // Every preset of the plugin's one model (4): the run must go on after the first failed. The
    // hang is cut at 0.5 s per child process; the other faults end their child at once.
    const ChildOutcome run = runIsolated(
        {SHADECHECK_EXE, "validate", "--plugin", std::string(TEST_PLUGIN_DIR) + "/test_plugin_" + f.kind + ".so",
         "--validator", "finiteness", "--plugin-timeout", f.kind == "hang" ? "0.5" : "60", "--json", (dir / "r.json").string(), "--junit",
         (dir / "r.xml").string(), "--markdown", (dir / "r.md").string(), "--html", (dir / "report").string()},
        120s);
    ASSERT_EQ(run.kind, ChildOutcome::Kind::Exited) << run.describe();
    EXPECT_EQ(run.exitCode, 1) << run.output << run.errorOutput;
    const Report report = readJsonReport(dir / "r.json");
    ASSERT_GE(report.results.size(), 2u) << "one verdict per preset";
    for (const auto& r : report.results) {
        EXPECT_EQ(r.verdict, Verdict::Fail) << r.preset;
        EXPECT_NE((r.message + " " + r.worst.what).find(f.cause), std::string::npos)
            << r.preset << ": the verdict does not name the cause '" << f.cause << "': " << r.message << " / "
            << r.worst.what;
    }
    EXPECT_GT(fs::file_size(dir / "r.xml"), 0u);
    EXPECT_GT(fs::file_size(dir / "r.md"), 0u);
    EXPECT_TRUE(fs::exists(dir / "report" / "index.html"));
    EXPECT_TRUE(fs::exists(dir / "report" / "data.js"));
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Kinds, PluginFaults,
                         ::testing::Values(Fault{"segfault", "killed by SIGSEGV"}, Fault{"abort", "killed by SIGABRT"},
                                           Fault{"hang", "did not finish within the time limit"},
                                           Fault{"stack_overflow", "killed by SIGSEGV"},
                                           Fault{"nan", "eval = rgb(nan, nan, nan)"}, Fault{"garbage", "eval = rgb("}),
                         [](const ::testing::TestParamInfo<Fault>& p) { return p.param.kind; });

// shadecheck validate on test_plugin_<kind>: every validator, both presets, the JSON report.
struct PluginRun {
    ChildOutcome process;
    Report report;
};

PluginRun validateEverything(const std::string& kind) {
    const fs::path dir = fs::temp_directory_path() / ("shadecheck-misbehaving-" + std::to_string(::getpid()) + "-" + kind);
    fs::remove_all(dir);
    fs::create_directories(dir);
    PluginRun run;
    run.process = runIsolated({SHADECHECK_EXE, "validate", "--plugin", std::string(TEST_PLUGIN_DIR) + "/test_plugin_" + kind + ".so",
                               "--json", (dir / "r.json").string()},
                              300s);
    if (fs::exists(dir / "r.json")) run.report = readJsonReport(dir / "r.json");
    fs::remove_all(dir);
    return run;
}

std::map<std::string, Verdict> verdicts(const Report& report) {
    std::map<std::string, Verdict> byCase;
    for (const auto& r : report.results) byCase[r.model + "/" + r.preset + "/" + r.validator] = r.verdict;
    return byCase;
}

// A plugin that calls exit(0) inside eval ends its process as surely as a crash: the validator it
// was in fails naming that, and every other case still gets its verdict.
TEST(MisbehavingPlugins, ExitingWithZeroInACallLosesNoVerdict) {
    const PluginRun good = validateEverything("good");
    const PluginRun exits = validateEverything("exit0");
    ASSERT_EQ(good.process.kind, ChildOutcome::Kind::Exited) << good.process.describe();
    ASSERT_GE(good.report.results.size(), 10u) << good.process.errorOutput;
    ASSERT_EQ(exits.process.kind, ChildOutcome::Kind::Exited) << exits.process.describe();
    EXPECT_EQ(exits.process.exitCode, 1) << exits.process.errorOutput;
    std::map<std::string, Verdict> expected = verdicts(good.report), got = verdicts(exits.report);
    ASSERT_EQ(got.size(), expected.size()) << "every case of the good plugin has a verdict";
    int exited = 0;
    for (const auto& r : exits.report.results) {
        ASSERT_TRUE(expected.count(r.model + "/" + r.preset + "/" + r.validator)) << r.validator;
        if (r.message.find("exited with 0") == std::string::npos) continue;
        EXPECT_EQ(r.verdict, Verdict::Fail) << r.validator;
        ++exited;
    }
    EXPECT_GT(exited, 0) << "the exits are reported as such";
}

// Standard output is the plugin's to print on; the results travel on a channel of their own.
TEST(MisbehavingPlugins, APluginThatPrintsIsJudgedAsIfItDidNot) {
    const PluginRun good = validateEverything("good");
    const PluginRun prints = validateEverything("printf");
    ASSERT_EQ(prints.process.kind, ChildOutcome::Kind::Exited) << prints.process.describe();
    EXPECT_EQ(prints.process.exitCode, good.process.exitCode) << prints.process.errorOutput;
    EXPECT_EQ(verdicts(prints.report), verdicts(good.report));
    EXPECT_FALSE(prints.report.results.empty());
}

bool alive(pid_t pid) {
    if (::kill(pid, 0) != 0) return false;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';  // a zombie is gone
}

// Whatever a plugin forks is killed with the process that ran it.
TEST(MisbehavingPlugins, NothingAPluginForksOutlivesTheRun) {
    const fs::path pidFile = fs::temp_directory_path() / ("shadecheck-forked-" + std::to_string(::getpid()));
    fs::remove(pidFile);
    ::setenv("TEST_PLUGIN_PID_FILE", pidFile.c_str(), 1);
    const PluginRun run = validateEverything("forks");
    ::unsetenv("TEST_PLUGIN_PID_FILE");
    EXPECT_EQ(run.process.kind, ChildOutcome::Kind::Exited) << run.process.describe();
    EXPECT_FALSE(run.report.results.empty());
    std::ifstream pids(pidFile);
    std::vector<pid_t> forked;
    for (int pid; pids >> pid;) forked.push_back(pid);
    fs::remove(pidFile);
    ASSERT_FALSE(forked.empty()) << "the plugin forked nothing, so the test showed nothing";
    const auto deadline = std::chrono::steady_clock::now() + 5s;
    for (pid_t pid : forked) {
        while (alive(pid) && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(10ms);
        EXPECT_FALSE(alive(pid)) << "process " << pid << ", forked by the plugin, outlived the run";
        if (alive(pid)) ::kill(pid, SIGKILL);
    }
}

// A plugin whose create() hangs costs one timeout per model and preset, not one per validator.
TEST(MisbehavingPlugins, AHangInCreateCostsOneTimeoutPerPreset) {
    const fs::path dir = fs::temp_directory_path() / ("shadecheck-hang-create-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    ::setenv("TEST_PLUGIN_CREATE_LOG", (dir / "creates").c_str(), 1);
    const ChildOutcome run = runIsolated({SHADECHECK_EXE, "validate", "--plugin",
                                          std::string(TEST_PLUGIN_DIR) + "/test_plugin_hang_in_create.so", "--preset",
                                          "typical", "--plugin-timeout", "0.5", "--json", (dir / "r.json").string()},
                                         120s);
    ::unsetenv("TEST_PLUGIN_CREATE_LOG");
    ASSERT_EQ(run.kind, ChildOutcome::Kind::Exited) << run.describe();
    EXPECT_EQ(run.exitCode, 1) << run.errorOutput;
    const Report report = readJsonReport(dir / "r.json");
    std::ifstream log(dir / "creates");
    int creates = 0;
    for (std::string line; std::getline(log, line);) ++creates;
    fs::remove_all(dir);
    // One child entered create() and hung; seven would mean each validator waited out its own.
    EXPECT_EQ(creates, 1) << "the hang was waited out more than once";
    EXPECT_EQ(report.results.size(), 7u) << "every validator of the preset has its verdict";
    for (const auto& r : report.results) {
        EXPECT_EQ(r.verdict, Verdict::Fail) << r.validator;
        EXPECT_NE(r.message.find("did not finish within the time limit"), std::string::npos) << r.message;
        EXPECT_NE(r.worst.what.find("create"), std::string::npos) << r.worst.what;
    }
}

// --plugin-memory bounds each worker's address space: a plugin that allocates beyond it gets a
// failed allocation (this one then aborts), and within it the same plugin runs.
TEST(MisbehavingPlugins, AllocationsBeyondThePluginMemoryLimitFail) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "sanitizer builds run plugins without the limit (AddressSanitizer needs the address space)";
#endif
    auto run = [](const char* mebibytes) {
        return runIsolated({SHADECHECK_EXE, "validate", "--plugin", std::string(TEST_PLUGIN_DIR) + "/test_plugin_allocates.so",
                            "--preset", "typical", "--validator", "finiteness", "--plugin-memory", mebibytes},
                           120s);
    };
    const ChildOutcome limited = run("256");
    ASSERT_EQ(limited.kind, ChildOutcome::Kind::Exited) << limited.describe();
    EXPECT_EQ(limited.exitCode, 1) << limited.output << limited.errorOutput;
    EXPECT_NE(limited.output.find("killed by SIGABRT"), std::string::npos) << limited.output;
    const ChildOutcome enough = run("4096");
    ASSERT_EQ(enough.kind, ChildOutcome::Kind::Exited) << enough.describe();
    EXPECT_EQ(enough.exitCode, 0) << enough.output << enough.errorOutput;
}

}  // namespace
}  // namespace shadecheck
