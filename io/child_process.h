// Running another program and waiting for it: in a process group of its own (so that whatever it
// forks is killed with it when it ends), with a time limit, its output collected or passed
// through, and descriptors or a protocol pipe handed to it. Plugins (plugin/isolated_process.h),
// the scene tool and the benchmarks all run this way.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace shadecheck {

struct ChildProcess {
    // Where its standard output and error go: collected into ChildExit, passed through to ours,
    // or both into `outputFile` (created or truncated), in the order written, as `>file 2>&1`.
    enum class Output { Collected, Ours, File };

    std::vector<std::string> argv{};          // argv[0]: a path, or a name looked up in PATH
    std::chrono::milliseconds timeout{0};     // 0: no limit
    Output output = Output::Collected;
    std::filesystem::path outputFile{};
    // Its own process group, killed whole when it ends. Off, it stays in ours, so that the
    // terminal's Ctrl-C reaches it too (for long runs whose output passes through).
    bool ownProcessGroup = true;
    std::vector<std::string> environment{};   // "NAME=value", replacing our NAME if we have one
    std::vector<std::pair<int, int>> descriptors{};  // {ours, its}: our descriptor given to it as its
    int protocolDescriptor = -1;              // its descriptor of a pipe collected whole, or -1
};

struct ChildExit {
    enum class Kind { Exited, Signaled, TimedOut, SpawnFailed };
    Kind kind = Kind::SpawnFailed;
    int exitCode = -1;
    int signal = 0;
    std::string output;       // its standard output (the last 64 KiB), when collected
    std::string errorOutput;  // its standard error (the last 64 KiB) when collected; why it could not start
    std::string protocol;     // what it wrote on the protocol pipe, whole
    double seconds = 0.0;

    // "exited with 2", "killed by SIGSEGV (segmentation fault; ...)", "did not finish within the
    // time limit", "could not be started: ...".
    std::string describe() const;
    // The non-empty lines of the standard output.
    std::vector<std::string> outputLines() const;
    // The non-empty lines of the protocol pipe.
    std::vector<std::string> protocolLines() const;
    // The last `count` non-empty lines of the standard error, joined by newlines.
    std::string errorTail(std::size_t count) const;
    // As a shell reports it: the exit code, 128 + the signal, 124 for a timeout, 127 when it
    // could not be started.
    int shellStatus() const;
};

ChildExit runChild(const ChildProcess& child);

// "SIGSEGV (segmentation fault; a stack overflow ends this way too)".
std::string describeSignal(int signal);

}  // namespace shadecheck
