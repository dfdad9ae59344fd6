// Timing for the trade runner: the median of repeated timed runs of a piece of work, with the
// interquartile spread, so one preempted run does not move the figure.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

#include "bench/median.h"

namespace shadecheck::trade {

struct Timing {
    double medianNs = 0.0;  // per unit of work
    double spread = 0.0;    // (Q3 − Q1) / median
};

// The median and interquartile spread of repeated timings (bench/median.h's quantile rule).
inline Timing timingOf(const std::vector<double>& times) {
    Timing t;
    t.medianNs = bench::median(times);
    t.spread = t.medianNs > 0.0 ? (bench::quantile(times, 0.75) - bench::quantile(times, 0.25)) / t.medianNs : 0.0;
    return t;
}

// Runs `work` (which performs `units` units of work) once untimed to warm caches, then `repeats`
// times, each timed run repeating `work` until it has taken at least `minimumNs` (so short work
// is not timed at the clock's resolution). Returns the median time per unit.
template <typename Work>
Timing timeMedian(Work&& work, double units, int repeats, double minimumNs = 2e6) {
    using Clock = std::chrono::steady_clock;
    work();
    std::vector<double> perUnit;
    for (int r = 0; r < repeats; ++r) {
        std::size_t calls = 0;
        const auto start = Clock::now();
        double elapsed = 0.0;
        do {
            work();
            ++calls;
            elapsed = std::chrono::duration<double, std::nano>(Clock::now() - start).count();
        } while (elapsed < minimumNs);
        perUnit.push_back(elapsed / (static_cast<double>(calls) * units));
    }
    return timingOf(std::move(perUnit));
}

}  // namespace shadecheck::trade
