#include "io/child_process.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace shadecheck {
namespace {

using namespace std::chrono_literals;

// Whether `pid` still runs: it exists and is not a zombie (in a container, PID 1 may never reap
// an orphan, so a killed one can stay a zombie). Waits up to a second for a kill to land.
bool stillRuns(pid_t pid) {
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
        std::string text;
        if (!std::getline(stat, text)) return false;
        const std::size_t close = text.rfind(')');
        if (close == std::string::npos || close + 2 >= text.size() || text[close + 2] == 'Z') return false;
        std::this_thread::sleep_for(10ms);
    }
    return true;
}

ChildExit shell(const std::string& script, ChildProcess options = {}) {
    options.argv = {"/bin/sh", "-c", script};
    return runChild(options);
}

TEST(ChildProcess, CollectsBothOutputsAndTheExitCode) {
    const ChildExit child = shell("echo out; echo err >&2; echo more >&2; exit 3");
    EXPECT_EQ(child.kind, ChildExit::Kind::Exited);
    EXPECT_EQ(child.exitCode, 3);
    EXPECT_EQ(child.outputLines(), std::vector<std::string>{"out"});
    EXPECT_EQ(child.errorTail(1), "more");
    EXPECT_EQ(child.errorTail(5), "err\nmore");
    EXPECT_EQ(child.describe(), "exited with 3");
    EXPECT_EQ(child.shellStatus(), 3);
}

TEST(ChildProcess, ASignalATimeoutAndAMissingExecutableAreToldApart) {
    const ChildExit killed = shell("kill -SEGV $$");
    EXPECT_EQ(killed.kind, ChildExit::Kind::Signaled);
    EXPECT_EQ(killed.signal, SIGSEGV);
    EXPECT_EQ(killed.shellStatus(), 128 + SIGSEGV);
    EXPECT_NE(killed.describe().find("SIGSEGV"), std::string::npos) << killed.describe();

    // The shell prints its PID and becomes the sleep: killed at its time limit, it is gone.
    const ChildExit hung = shell("echo $$; exec sleep 30", {.timeout = 200ms});
    EXPECT_EQ(hung.kind, ChildExit::Kind::TimedOut);
    EXPECT_EQ(hung.shellStatus(), 124);
    ASSERT_EQ(hung.outputLines().size(), 1u);
    EXPECT_FALSE(stillRuns(std::atoi(hung.outputLines()[0].c_str()))) << "the child was not killed at its time limit";

    const ChildExit missing = runChild({.argv = {"/nonexistent/tool"}});
    EXPECT_EQ(missing.kind, ChildExit::Kind::SpawnFailed);
    EXPECT_EQ(missing.shellStatus(), 127);
    EXPECT_NE(missing.describe().find("/nonexistent/tool"), std::string::npos) << missing.describe();
}

TEST(ChildProcess, WhatTheChildForksDiesWithIt) {
    // The grandchild would hold the output pipe open for 30 s, past the 20 s limit (the run would
    // end TimedOut); killing the group when the shell exits ends it at once.
    const ChildExit child = shell("sleep 30 & echo $!", {.timeout = 20s});
    ASSERT_EQ(child.kind, ChildExit::Kind::Exited) << child.describe();
    ASSERT_EQ(child.outputLines().size(), 1u);
    const pid_t grandchild = std::atoi(child.outputLines()[0].c_str());
    ASSERT_GT(grandchild, 0);
    EXPECT_FALSE(stillRuns(grandchild)) << "the grandchild " << grandchild << " outlived its parent";
}

TEST(ChildProcess, TheEnvironmentDescriptorsAndProtocolPipeReachTheChild) {
    ::setenv("SHADECHECK_CHILD_TEST", "ours", 1);
    int pipeFds[2];
    ASSERT_EQ(::pipe(pipeFds), 0);
    ASSERT_EQ(::write(pipeFds[1], "given\n", 6), 6);
    ::close(pipeFds[1]);
    const ChildExit child = shell("echo \"$SHADECHECK_CHILD_TEST\"; read line <&5; echo \"$line\"; echo proto >&4",
                                  {.environment = {"SHADECHECK_CHILD_TEST=theirs"},
                                   .descriptors = {{pipeFds[0], 5}},
                                   .protocolDescriptor = 4});
    ::close(pipeFds[0]);
    EXPECT_EQ(child.exitCode, 0) << child.errorOutput;
    EXPECT_EQ(child.outputLines(), (std::vector<std::string>{"theirs", "given"}));
    EXPECT_EQ(child.protocolLines(), std::vector<std::string>{"proto"});
}

TEST(ChildProcess, OutputPassedThroughOrToAFileIsNotCollected) {
    const ChildExit child = shell("echo shown; exit 4", {.output = ChildProcess::Output::Ours, .ownProcessGroup = false});
    EXPECT_EQ(child.exitCode, 4);
    EXPECT_TRUE(child.output.empty());

    const auto log = std::filesystem::path(::testing::TempDir()) / ("child-" + std::to_string(::getpid()) + ".log");
    const ChildExit logged =
        shell("echo one; echo two >&2; echo three", {.output = ChildProcess::Output::File, .outputFile = log});
    EXPECT_EQ(logged.exitCode, 0);
    EXPECT_TRUE(logged.output.empty() && logged.errorOutput.empty());
    std::ifstream in(log);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "one\ntwo\nthree\n") << "both streams, in the order written";
    std::filesystem::remove(log);
}

}  // namespace
}  // namespace shadecheck
