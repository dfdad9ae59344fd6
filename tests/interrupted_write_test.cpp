// SIGINT or SIGTERM arriving while `shadecheck validate` writes its reports leaves each report
// either byte for byte as it was or whole and new, and no temporary file behind. The signal is
// sent the moment the first temporary file or staging folder appears (inotify), so it lands
// during the writes; which file it lands in depends on scheduling, so a report renamed into
// place before the signal was handled may be new, but never partly written.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/folder_snapshot.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using shadecheck::test::readBytes;
using shadecheck::test::snapshot;

pid_t spawn(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    pid_t pid = -1;
    if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

// A report with every run of digits replaced by "0": two whole reports of the same request differ
// only in measured figures (wall seconds), a partly written one differs in its text.
std::string withoutFigures(const std::string& bytes) {
    std::string text;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        const bool digit = bytes[i] >= '0' && bytes[i] <= '9';
        if (!digit) text += bytes[i];
        else if (i == 0 || bytes[i - 1] < '0' || bytes[i - 1] > '9') text += '0';
    }
    return text;
}

// Waits until a name starting with "." (a temporary file or staging folder) is created in `dir`,
// up to `timeoutMs`; returns that name, or "" on timeout.
std::string waitForHiddenEntry(int inotifyFd, int timeoutMs) {
    alignas(inotify_event) char buffer[4096];
    pollfd p{inotifyFd, POLLIN, 0};
    while (::poll(&p, 1, timeoutMs) > 0) {
        const ssize_t n = ::read(inotifyFd, buffer, sizeof buffer);
        for (ssize_t at = 0; at < n;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
            if (event->len > 0 && event->name[0] == '.') return event->name;
            at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        }
    }
    return "";
}

struct Interruption {
    int signal;
    std::vector<std::string> outputs;  // the report options, relative to the work folder
};

class InterruptedWrite : public ::testing::TestWithParam<Interruption> {};

TEST_P(InterruptedWrite, LeavesEachReportOldOrWholeAndNoTemporaryFile) {
    const Interruption& c = GetParam();
    const fs::path dir = fs::temp_directory_path() / ("shadecheck-interrupt-" + std::to_string(::getpid()) + "-" +
                                                      std::to_string(c.signal) + "-" + std::to_string(c.outputs.size()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::vector<std::string> args = {SHADECHECK_EXE, "validate", "--model", "lambert", "--preset", "white",
                                     "--validator", "finiteness"};
    for (const auto& o : c.outputs) args.push_back(o[0] == '-' ? o : (dir / o).string());

    // The previous run's reports.
    pid_t first = spawn(args);
    ASSERT_GT(first, 0);
    int status = 0;
    ASSERT_EQ(::waitpid(first, &status, 0), first);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the first run failed, status " << status;
    const auto previous = snapshot(dir);
    ASSERT_GE(previous.size(), c.outputs.size() / 2);

    const int inotifyFd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    ASSERT_GE(inotifyFd, 0);
    ASSERT_GE(::inotify_add_watch(inotifyFd, dir.c_str(), IN_CREATE), 0);
    pid_t run = spawn(args);
    ASSERT_GT(run, 0);
    const std::string temp = waitForHiddenEntry(inotifyFd, 60000);
    ::kill(run, c.signal);
    ASSERT_EQ(::waitpid(run, &status, 0), run);
    ::close(inotifyFd);
    EXPECT_FALSE(temp.empty()) << "no temporary file appeared within 60 s";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == c.signal)
        << "the run was to end by signal " << c.signal << " (sent when '" << temp << "' appeared), status " << status;
    const auto after = snapshot(dir);
    EXPECT_EQ(after.size(), previous.size()) << "a file was left behind or lost (signal sent when '" << temp << "' appeared)";
    for (const auto& [name, bytes] : previous) {
        auto it = after.find(name);
        ASSERT_NE(it, after.end()) << name << " is gone";
        EXPECT_TRUE(it->second == bytes || withoutFigures(it->second) == withoutFigures(bytes))
            << name << " is neither the previous report nor a whole new one (signal sent when '" << temp << "' appeared)";
    }
    for (const auto& [name, bytes] : after)
        EXPECT_TRUE(previous.count(name)) << "left behind: " << name;
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Reports, InterruptedWrite,
    ::testing::Values(Interruption{SIGINT, {"--json", "r.json", "--junit", "r.xml", "--markdown", "r.md"}},
                      Interruption{SIGTERM, {"--json", "r.json", "--junit", "r.xml", "--markdown", "r.md"}},
                      Interruption{SIGINT, {"--html", "report"}}, Interruption{SIGTERM, {"--html", "report"}}),
    [](const ::testing::TestParamInfo<Interruption>& p) {
        return std::string(p.param.signal == SIGINT ? "Sigint" : "Sigterm") +
               (p.param.outputs.size() == 2 ? "DuringTheHtmlReport" : "DuringTheJsonReport");
    });

}  // namespace
