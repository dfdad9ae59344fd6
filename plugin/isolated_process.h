// Running untrusted work (a user's plugin) in a child process: its crash, abort, hang or stack
// overflow is observed by the parent, with the last call it was making, and the run goes on.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <vector>

#include "plugin/plugin_library.h"

namespace shadecheck {

struct ChildOutcome {
    enum class Kind { Exited, Signaled, TimedOut, SpawnFailed };
    Kind kind = Kind::SpawnFailed;
    int exitCode = -1;
    int signal = 0;
    std::string output;       // the child's standard output
    std::string errorOutput;  // its standard error (last 64 KiB)
    PluginCallRecord lastCall{};  // the last call into the plugin the child recorded
    double seconds = 0.0;

    // "exited with 0", "killed by SIGSEGV (segmentation fault) in eval(wi=..., wo=...)", ...
    std::string describe() const;
    // The non-empty lines of the standard output.
    std::vector<std::string> outputLines() const;
    // The last `count` non-empty lines of the standard error, joined by newlines.
    std::string errorTail(std::size_t count) const;
};

// Spawns argv[0] with argv, sharing a PluginCallRecord with it through a memory file on file
// descriptor 3 (named by SHADECHECK_CALL_RECORD_FD), collects its output, and kills it after
// `timeout`.
ChildOutcome runIsolated(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

// In the child: the shared call record, or nullptr when not run by runIsolated.
PluginCallRecord* sharedCallRecordFromEnvironment();

// "SIGSEGV (segmentation fault; a stack overflow ends this way too)".
std::string describeSignal(int signal);

std::string describeCall(const PluginCallRecord& call);

}  // namespace shadecheck
