#include "bench/tool/ready_threads.h"

#include <pthread.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace shadecheck::bench {

ReadyThreads::ReadyThreads(int threads) {
    if (pthread_getaffinity_np(pthread_self(), sizeof callerCpus_, &callerCpus_) != 0) CPU_ZERO(&callerCpus_);
    std::vector<int> cpus;
    for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(c, &callerCpus_)) cpus.push_back(c);
    // TBB runs no more threads than its arena holds, whatever the caller asked for.
    const int expected = std::max(1, std::min(threads, tbb::this_task_arena::max_concurrency()));
    std::atomic<int> arrived{0}, pinnedCount{0};
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    // One task per thread, each waiting for the others: no thread can take two, so every thread
    // TBB has comes in (or the deadline passes).
    tbb::parallel_for(0, expected, 1, [&](int) {
        const int slot = tbb::this_task_arena::current_thread_index();
        if (!cpus.empty() && slot >= 0) {
            cpu_set_t one;
            CPU_ZERO(&one);
            CPU_SET(cpus[std::size_t(slot) % cpus.size()], &one);
            if (pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0) pinnedCount.fetch_add(1);
        }
        arrived.fetch_add(1);
        while (arrived.load() < expected && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    });
    pinned_ = arrived.load() == expected && pinnedCount.load() == expected;
}

ReadyThreads::~ReadyThreads() {
    if (CPU_COUNT(&callerCpus_) > 0) pthread_setaffinity_np(pthread_self(), sizeof callerCpus_, &callerCpus_);
}

}  // namespace shadecheck::bench
