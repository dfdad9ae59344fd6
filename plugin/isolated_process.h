// Running untrusted work (a user's plugin) in a child process: its crash, abort, hang or stack
// overflow is observed by the parent, with the last call it was making, and the run goes on.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "plugin/plugin_library.h"

namespace shadecheck {

struct ChildOutcome {
    enum class Kind { Exited, Signaled, TimedOut, SpawnFailed };
    Kind kind = Kind::SpawnFailed;
    int exitCode = -1;
    int signal = 0;
    std::string output;       // the child's standard output (last 64 KiB): the plugin may print there
    std::string errorOutput;  // its standard error (last 64 KiB)
    std::string protocol;     // what it wrote on the protocol channel (writeProtocolLine), whole
    PluginCallRecord lastCall{};  // the last call into the plugin the child recorded
    double seconds = 0.0;

    // "exited with 0", "killed by SIGSEGV (segmentation fault) in eval(wi=..., wo=...)", ...
    std::string describe() const;
    // The non-empty lines of the standard output.
    std::vector<std::string> outputLines() const;
    // The non-empty lines of the protocol channel.
    std::vector<std::string> protocolLines() const;
    // The last `count` non-empty lines of the standard error, joined by newlines.
    std::string errorTail(std::size_t count) const;
};

// Spawns argv[0] with argv in a process group of its own, sharing a PluginCallRecord with it
// through a memory file on file descriptor 3 (named by SHADECHECK_CALL_RECORD_FD) and giving it a
// protocol channel on descriptor 4 (SHADECHECK_PROTOCOL_FD) apart from its standard output, which
// the code it runs may print to. Collects all three, kills it after `timeout`, and kills its
// process group when it ends, so nothing it forked outlives it.
ChildOutcome runIsolated(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

// In the child: writes `line` and a newline on the protocol channel (standard output when not run
// by runIsolated). Throws std::runtime_error when the parent is gone.
void writeProtocolLine(std::string_view line);

// In the child: the shared call record, or nullptr when not run by runIsolated.
PluginCallRecord* sharedCallRecordFromEnvironment();

// "SIGSEGV (segmentation fault; a stack overflow ends this way too)".
std::string describeSignal(int signal);

std::string describeCall(const PluginCallRecord& call);

}  // namespace shadecheck
