#include "bench/tool/ready_threads.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>

namespace shadecheck::bench {
namespace {

cpu_set_t callerCpus() {
    cpu_set_t cpus;
    EXPECT_EQ(pthread_getaffinity_np(pthread_self(), sizeof cpus, &cpus), 0);
    return cpus;
}

TEST(ReadyThreads, PinsEachThreadToACpuOfItsOwnAndRestoresTheCaller) {
    const cpu_set_t before = callerCpus();
    const int available = CPU_COUNT(&before);
    const int threads = std::min(available, 2);
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    {
        const ReadyThreads ready(threads);
        EXPECT_TRUE(ready.pinned());
        const cpu_set_t during = callerCpus();
        EXPECT_EQ(CPU_COUNT(&during), 1);
        // Every thread that then works holds one CPU, and no two threads hold the same one.
        std::mutex m;
        std::set<int> cpus;
        std::atomic<int> arrived{0};
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
        tbb::parallel_for(0, threads, 1, [&](int) {
            const cpu_set_t mine = callerCpus();
            EXPECT_EQ(CPU_COUNT(&mine), 1);
            for (int c = 0; c < CPU_SETSIZE; ++c)
                if (CPU_ISSET(c, &mine)) {
                    const std::lock_guard lock(m);
                    cpus.insert(c);
                }
            arrived.fetch_add(1);
            while (arrived.load() < threads && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
        });
        EXPECT_EQ(int(cpus.size()), threads);
    }
    const cpu_set_t after = callerCpus();
    EXPECT_TRUE(CPU_EQUAL(&before, &after));
}

}  // namespace
}  // namespace shadecheck::bench
