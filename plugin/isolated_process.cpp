#include "plugin/isolated_process.h"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "io/unique_fd.h"
#include "io/write_all.h"

namespace shadecheck {
namespace {

constexpr int kCallRecordFd = 3;
constexpr int kProtocolFd = 4;
constexpr const char* kCallRecordVariable = "SHADECHECK_CALL_RECORD_FD";
constexpr const char* kProtocolVariable = "SHADECHECK_PROTOCOL_FD";

}  // namespace

std::string describeCall(const PluginCallRecord& call) {
    if (call.calls == 0) return "before any call into the plugin";
    std::ostringstream out;
    out.precision(17);
    std::string f = call.function;
    const double* a = call.arguments;
    if (f == "eval" || f == "pdf") {
        out << f << "(wi=(" << a[0] << ", " << a[1] << ", " << a[2] << "), wo=(" << a[3] << ", " << a[4] << ", " << a[5]
            << "))";
    } else if (f == "eval_batch" || f == "pdf_batch") {
        out << f << "(" << static_cast<unsigned long long>(a[0]) << " pairs, the first wi=(" << a[1] << ", " << a[2]
            << ", " << a[3] << "), wo=(" << a[4] << ", " << a[5] << ", " << a[6] << "))";
    } else if (f == "sample") {
        out << "sample(wo=(" << a[0] << ", " << a[1] << ", " << a[2] << "), u=(" << a[3] << ", " << a[4]
            << "), uLobe=" << a[5] << ")";
    } else {
        out << f << "()";
    }
    out << ", call " << call.calls;
    return out.str();
}

std::string ChildOutcome::describe() const {
    switch (kind) {
        case Kind::Signaled: return ChildExit::describe() + " in " + describeCall(lastCall);
        case Kind::TimedOut: return ChildExit::describe() + " (a hang or an endless loop) in " + describeCall(lastCall);
        case Kind::Exited:
        case Kind::SpawnFailed: break;
    }
    return ChildExit::describe();
}

void writeProtocolLine(std::string_view line) {
    const char* fdText = std::getenv(kProtocolVariable);
    const int fd = fdText ? std::atoi(fdText) : STDOUT_FILENO;
    if (!fdText) std::fflush(stdout);
    std::string text(line);
    text.push_back('\n');
    if (const int error = writeAll(fd, text); error != 0)
        throw std::runtime_error(std::string("writing to the parent: ") + std::strerror(error));
}

void recordStep(PluginCallRecord* record, std::string_view step) {
    if (!record) return;
    const std::size_t n = std::min(step.size(), sizeof record->function - 1);
    std::memcpy(record->function, step.data(), n);
    record->function[n] = '\0';
    std::fill(std::begin(record->arguments), std::end(record->arguments), 0.0);
    ++record->calls;
}

PluginCallRecord* sharedCallRecordFromEnvironment() {
    const char* fdText = std::getenv(kCallRecordVariable);
    if (!fdText) return nullptr;
    int fd = std::atoi(fdText);
    void* p = ::mmap(nullptr, sizeof(PluginCallRecord), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    return p == MAP_FAILED ? nullptr : static_cast<PluginCallRecord*>(p);
}

ChildOutcome runIsolated(const std::vector<std::string>& argv, std::chrono::milliseconds timeout) {
    ChildOutcome outcome;
    // Close-on-exec: runChild hands it to the child as descriptor 3 and to no other process.
    const UniqueFd record(::memfd_create("shadecheck-call-record", MFD_CLOEXEC));
    if (record.fd < 0 || ::ftruncate(record.fd, sizeof(PluginCallRecord)) != 0) {
        outcome.errorOutput = std::string("memfd_create: ") + std::strerror(errno);
        return outcome;
    }
    void* shared = ::mmap(nullptr, sizeof(PluginCallRecord), PROT_READ | PROT_WRITE, MAP_SHARED, record.fd, 0);
    if (shared == MAP_FAILED) {
        outcome.errorOutput = std::string("mmap: ") + std::strerror(errno);
        return outcome;
    }
    std::memset(shared, 0, sizeof(PluginCallRecord));
    // In a sanitizer build the child would turn a fatal signal into its own report and exit 1;
    // let the signal through so the parent sees what the plugin did. Ignored without ASan.
    const char* asanOptions = std::getenv("ASAN_OPTIONS");
    const std::string passSignals = "handle_segv=0:handle_abort=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0";
    const ChildProcess child{
        .argv = argv,
        .timeout = timeout,
        .environment = {std::string(kCallRecordVariable) + "=" + std::to_string(kCallRecordFd),
                        std::string(kProtocolVariable) + "=" + std::to_string(kProtocolFd),
                        "ASAN_OPTIONS=" + (asanOptions && *asanOptions ? std::string(asanOptions) + ":" : "") + passSignals},
        .descriptors = {{record.fd, kCallRecordFd}},
        .protocolDescriptor = kProtocolFd};
    static_cast<ChildExit&>(outcome) = runChild(child);
    std::memcpy(&outcome.lastCall, shared, sizeof(PluginCallRecord));
    outcome.lastCall.function[sizeof outcome.lastCall.function - 1] = '\0';
    ::munmap(shared, sizeof(PluginCallRecord));
    return outcome;
}

}  // namespace shadecheck
