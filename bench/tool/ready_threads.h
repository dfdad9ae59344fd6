// The render's threads made ready before a timed parallel run: every thread TBB will use awake and
// on a CPU of its own. Without it, this project's 2-vCPU virtual machines sometimes ran both of a
// 5 ms render's threads on one vCPU while the other stayed halted (perf record -a), and an idle
// vCPU took milliseconds to wake: the time then measured the scheduler, not the renderer.
#pragma once

#include <sched.h>

namespace shadecheck::bench {

class ReadyThreads {
public:
    // Returns once `threads` TBB threads (the caller's among them; fewer where TBB's arena holds
    // fewer) have each pinned themselves to one of the process's CPUs, a different one each while
    // there are enough, or after a second.
    explicit ReadyThreads(int threads);
    // The calling thread's CPUs are restored (processes it starts inherit them); TBB's workers stay
    // pinned until the next ReadyThreads pins them again.
    ~ReadyThreads();
    ReadyThreads(const ReadyThreads&) = delete;
    ReadyThreads& operator=(const ReadyThreads&) = delete;

    // Whether every thread was pinned and all of them arrived.
    bool pinned() const { return pinned_; }

private:
    cpu_set_t callerCpus_{};  // empty where they could not be read: nothing to pin or restore
    bool pinned_ = false;
};

}  // namespace shadecheck::bench
