// Holding off SIGINT, SIGTERM and SIGHUP while files are replaced, so that an interrupted run
// leaves each file either old or new, and no temporary file: the signal takes effect when the
// last write in progress ends.
#pragma once

namespace shadecheck {

// While at least one of these lives (in any thread), SIGINT, SIGTERM and SIGHUP are recorded
// instead of ending the process; when the last one is destroyed, a recorded signal ends the
// process the usual way (default action, so the exit status still says which signal). A signal
// that the program ignores or handles itself is left alone.
class DeferredTermination {
public:
    DeferredTermination();
    ~DeferredTermination();
    DeferredTermination(const DeferredTermination&) = delete;
    DeferredTermination& operator=(const DeferredTermination&) = delete;

    // A signal has arrived: a writer checks this before its rename and, if so, removes its
    // temporary file instead, so the previous file stays as it was.
    bool interrupted() const;
};

}  // namespace shadecheck
