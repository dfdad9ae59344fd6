// Each way a user's plugin can fail (crash, abort, hang, stack overflow, NaN everywhere, garbage)
// gives its cases a failed verdict that names the cause, while the run goes on to its last case
// and writes every report.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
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

}  // namespace
}  // namespace shadecheck
