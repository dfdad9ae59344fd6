#include "io/deferred_termination.h"

#include <atomic>
#include <csignal>
#include <mutex>

namespace shadecheck {
namespace {

// Process-wide by necessity: a signal handler reaches only static storage, and a signal may be
// delivered to any thread.
std::atomic<int> writesInProgress{0};
volatile std::sig_atomic_t pendingSignal = 0;
std::once_flag handlersInstalled;
constexpr int kDeferredSignals[] = {SIGINT, SIGTERM, SIGHUP};

// Async-signal-safe: sigaction and raise only.
void terminateBy(int signal) {
    struct sigaction defaultAction {};
    defaultAction.sa_handler = SIG_DFL;
    sigemptyset(&defaultAction.sa_mask);
    ::sigaction(signal, &defaultAction, nullptr);
    ::raise(signal);
}

void onSignal(int signal) {
    if (writesInProgress.load() > 0) {
        pendingSignal = signal;
        return;
    }
    terminateBy(signal);
}

void installHandlers() {
    static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the counter");
    for (int signal : kDeferredSignals) {
        struct sigaction previous {};
        ::sigaction(signal, nullptr, &previous);
        if ((previous.sa_flags & SA_SIGINFO) != 0 || previous.sa_handler != SIG_DFL) continue;
        struct sigaction action {};
        action.sa_handler = onSignal;
        sigemptyset(&action.sa_mask);
        action.sa_flags = SA_RESTART;  // a write() or fsync() in progress resumes
        ::sigaction(signal, &action, nullptr);
    }
}

}  // namespace

DeferredTermination::DeferredTermination() {
    std::call_once(handlersInstalled, installHandlers);
    ++writesInProgress;
}

bool DeferredTermination::interrupted() const { return pendingSignal != 0; }

DeferredTermination::~DeferredTermination() {
    if (--writesInProgress == 0 && pendingSignal != 0) {
        const int signal = pendingSignal;
        pendingSignal = 0;
        terminateBy(signal);
    }
}

}  // namespace shadecheck
