// Running untrusted work (a user's plugin) in a child process: its crash, abort, hang or stack
// overflow is observed by the parent, with the last call it was making, and the run goes on.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "io/child_process.h"
#include "plugin/plugin_library.h"

namespace shadecheck {

// A plugin worker's end: how its process ended (io/child_process.h) and the last call into the
// plugin it recorded.
struct ChildOutcome : ChildExit {
    PluginCallRecord lastCall{};

    // "exited with 0", "killed by SIGSEGV (segmentation fault) in eval(wi=..., wo=...)", ...
    std::string describe() const;
};

// Runs argv[0] with argv as runChild does (its own process group, killed after `timeout` and when
// it ends), sharing a PluginCallRecord with it through a memory file on file descriptor 3 (named
// by SHADECHECK_CALL_RECORD_FD) and giving it a protocol channel on descriptor 4
// (SHADECHECK_PROTOCOL_FD) apart from its standard output, which the code it runs may print to.
ChildOutcome runIsolated(const std::vector<std::string>& argv, std::chrono::milliseconds timeout);

// In the child: writes `line` and a newline on the protocol channel (standard output when not run
// by runIsolated). Throws std::runtime_error when the parent is gone.
void writeProtocolLine(std::string_view line);

// In the child: the shared call record, or nullptr when not run by runIsolated.
PluginCallRecord* sharedCallRecordFromEnvironment();

// In the child: records the step it is in, as a plugin's calls are recorded (a shader worker:
// kPipelineStep while the driver makes the compute pipeline). Does nothing without a record.
void recordStep(PluginCallRecord* record, std::string_view step);
inline constexpr std::string_view kPipelineStep = "pipeline";

std::string describeCall(const PluginCallRecord& call);

}  // namespace shadecheck
