// scripts/regenerate-references on a copy of one small reference scene: a whole run replaces
// scene.pov and povray.exr there (and nothing in references/); SIGINT (to the process group, as
// Ctrl-C sends it) or SIGTERM (to the script) in the middle of the export or of the POV-Ray
// render leaves the previous two files byte for byte and no temporary file behind.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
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

// The smallest reference (128×96, one sphere): POV-Ray renders it in well under a second.
const fs::path kSceneSource = fs::path(SHADECHECK_REFERENCES_DIR) / "01_diffuse_sphere";
const std::string kPreviousPov = "// the previous scene.pov: must survive an interrupted run\n";
const std::string kPreviousExr = "the previous povray.exr: must survive an interrupted run\n";

// Starts the script in its own process group (so a signal to the group reaches it and its
// children, as a terminal's Ctrl-C does), output to /dev/null.
pid_t spawnScript(const fs::path& references) {
    std::vector<std::string> args = {SHADECHECK_SOURCE_DIR "/scripts/regenerate-references", "--references",
                                     references.string(), PROJECT_BINARY_DIR, "01_diffuse_sphere"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attributes, 0);
    pid_t pid = -1;
    if (posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), environ) != 0) pid = -1;
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    return pid;
}

// Waits until a name starting with `prefix` is created in the watched folder, up to `timeoutMs`;
// returns that name, or "" on timeout.
std::string waitForEntry(int inotifyFd, const std::string& prefix, int timeoutMs) {
    alignas(inotify_event) char buffer[4096];
    pollfd p{inotifyFd, POLLIN, 0};
    while (::poll(&p, 1, timeoutMs) > 0) {
        const ssize_t n = ::read(inotifyFd, buffer, sizeof buffer);
        for (ssize_t at = 0; at < n;) {
            const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
            if (event->len > 0 && std::string(event->name).starts_with(prefix)) return event->name;
            at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
        }
    }
    return "";
}

// The processes of process group `group` that can still write ("pid (command) state" each). A
// zombie cannot, and is not counted: in a LeakSanitizer build, a tool killed during its exit-time
// leak check orphans the checker's tracer, which stays a zombie until init reaps it.
std::vector<std::string> runningInGroup(pid_t group) {
    std::vector<std::string> running;
    std::error_code error;
    for (fs::directory_iterator it("/proc", error), end; !error && it != end; it.increment(error)) {
        std::ifstream in(it->path() / "stat");
        std::string stat;
        if (!std::getline(in, stat)) continue;  // not a process, or it has just ended
        // "pid (command) state ppid pgrp ...": the command may hold spaces and parentheses.
        const auto close = stat.rfind(')');
        if (close == std::string::npos) continue;
        std::istringstream fields(stat.substr(close + 1));
        char state = 0;
        long parent = 0, processGroup = 0;
        if (fields >> state >> parent >> processGroup && processGroup == group && state != 'Z' && state != 'X')
            running.push_back(stat.substr(0, close + 3));
    }
    return running;
}

class RegenerateReferences : public ::testing::Test {
protected:
    void SetUp() override {
        if (std::system("command -v povray >/dev/null 2>&1") != 0) GTEST_SKIP() << "povray is not installed";
        // A parameterised test's name holds a '/'.
        std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
        for (char& c : test)
            if (c == '/') c = '-';
        references_ = fs::temp_directory_path() / ("shadecheck-regenerate-" + std::to_string(::getpid()) + "-" + test);
        fs::remove_all(references_);
        scene_ = references_ / "01_diffuse_sphere";
        fs::create_directories(scene_);
        fs::copy_file(kSceneSource / "scene.json", scene_ / "scene.json");
        std::ofstream(scene_ / "scene.pov", std::ios::binary) << kPreviousPov;
        std::ofstream(scene_ / "povray.exr", std::ios::binary) << kPreviousExr;
    }
    void TearDown() override {
        if (!references_.empty()) fs::remove_all(references_);
    }
    fs::path references_, scene_;
};

TEST_F(RegenerateReferences, AWholeRunReplacesBothFilesOfTheCopyOnly) {
    const auto committed = snapshot(kSceneSource);
    const pid_t run = spawnScript(references_);
    ASSERT_GT(run, 0);
    int status = 0;
    ASSERT_EQ(::waitpid(run, &status, 0), run);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
    const auto after = snapshot(scene_);
    ASSERT_EQ(after.size(), 3u) << "a temporary file was left behind, or a file is missing";
    EXPECT_TRUE(after.at("scene.pov").starts_with("#version 3.7;")) << after.at("scene.pov").substr(0, 80);
    // OpenEXR magic number 20000630 = 0x01312f76, stored little-endian.
    EXPECT_TRUE(after.at("povray.exr").starts_with(std::string("\x76\x2f\x31\x01", 4))) << "not an EXR file";
    EXPECT_TRUE(snapshot(kSceneSource) == committed) << "the run changed the committed reference " << kSceneSource;
}

struct Interruption {
    int signal;
    bool toGroup;        // the whole process group (Ctrl-C) or the script alone (kill)
    std::string during;  // the name whose creation marks the step: the export's or POV-Ray's
};

class InterruptedRegeneration : public RegenerateReferences, public ::testing::WithParamInterface<Interruption> {};

TEST_P(InterruptedRegeneration, LeavesThePreviousFilesByteForByteAndNoTemporaryFile) {
    const Interruption& c = GetParam();
    const auto before = snapshot(scene_);
    const int inotifyFd = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
    ASSERT_GE(inotifyFd, 0);
    ASSERT_GE(::inotify_add_watch(inotifyFd, scene_.c_str(), IN_CREATE), 0);
    const pid_t run = spawnScript(references_);
    ASSERT_GT(run, 0);
    const std::string seen = waitForEntry(inotifyFd, c.during, 60000);
    ::kill(c.toGroup ? -run : run, c.signal);
    int status = 0;
    ASSERT_EQ(::waitpid(run, &status, 0), run);
    ::close(inotifyFd);
    EXPECT_FALSE(seen.empty()) << "no '" << c.during << "*' appeared within 60 s";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == c.signal)
        << "the script was to end by signal " << c.signal << " (sent when '" << seen << "' appeared), status " << status;
    // The script stops its step and waits for it before it ends, so no process is left running in
    // its group: one (an export or a POV-Ray render) could write a temporary file after the
    // snapshot below.
    const auto outlived = runningInGroup(run);
    if (!outlived.empty()) ::kill(-run, SIGKILL);
    std::string names;
    for (const auto& process : outlived) names += " " + process;
    EXPECT_TRUE(outlived.empty()) << "a step the script started outlived it:" << names << " (signal sent when '" << seen
                                  << "' appeared)";
    const auto after = snapshot(scene_);
    for (const auto& [name, bytes] : after)
        EXPECT_TRUE(before.count(name)) << "left behind: " << name << " (signal sent when '" << seen << "' appeared)";
    for (const auto& [name, bytes] : before) {
        auto it = after.find(name);
        ASSERT_NE(it, after.end()) << name << " is gone";
        EXPECT_TRUE(it->second == bytes) << name << " changed (signal sent when '" << seen << "' appeared)";
    }
}

INSTANTIATE_TEST_SUITE_P(
    Signals, InterruptedRegeneration,
    // The export writes "..scene.pov.tmp.tmp.XXXXXX" (io/atomic_file.h) before it renames it to
    // ".scene.pov.tmp"; the script creates ".povray.log" as it starts POV-Ray.
    ::testing::Values(Interruption{SIGINT, true, "..scene.pov.tmp"}, Interruption{SIGTERM, false, "..scene.pov.tmp"},
                      Interruption{SIGINT, true, ".povray.log"}, Interruption{SIGTERM, false, ".povray.log"}),
    [](const ::testing::TestParamInfo<Interruption>& p) {
        return std::string(p.param.signal == SIGINT ? "SigintToTheGroup" : "SigtermToTheScript") +
               (p.param.during == ".povray.log" ? "DuringThePovrayRender" : "DuringTheExport");
    });

}  // namespace
