// The speed/accuracy trade: for every axis where accuracy is bought with time (Fresnel, pow,
// precision, SIMD width, renderer path, Monte Carlo sample count, table resolution, SH order), the
// error and the time of each variant measured side by side in one run, and the Pareto front.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace shadecheck::trade {

// One way of computing the same quantity: its error against the axis's reference and its time.
struct TradeVariant {
    std::string name;
    double error = 0.0;                // the axis's error metric (what the Pareto front uses)
    std::optional<double> errorUlps;   // the same error in units in the last place, where meaningful
    std::optional<double> rmsError;    // root-mean-square error, where the metric is a maximum
    std::optional<double> maxError;    // the maximum error, where the metric is an RMS
    double timeNs = 0.0;               // median time per unit of work (axis.timeUnit)
    double timeSpread = 0.0;           // (upper quartile − lower quartile) / median of the repeats
    std::string worstCase;             // where the error is largest, when it has a place
    std::string check;                 // how the timed results were checked, with the figure
    // Filled by paretoFront: on the front (no other variant is at least as good in both error and
    // time and better in one), or the name of a variant that dominates it.
    bool onFront = false;
    std::string dominatedBy;
};

struct TradeAxis {
    std::string name;         // "fresnel-gold", "pow", ...
    std::string description;  // what is traded, on which model or scene
    std::string reference;    // what the error is measured against
    std::string errorMetric;  // "max relative error over the direction grid", ...
    std::string timeUnit;     // "ns per evaluation", "ns per pixel", "ns per estimate"
    std::vector<TradeVariant> variants;
};

// quick: small inputs and few repeats (seconds; for tests and the main job); full: the figures.
enum class TradeSize { Quick, Full };

struct TradeOptions {
    TradeSize size = TradeSize::Full;
    std::string axisFilter;  // only axes whose name contains this (empty: all)
    std::string references;  // folder of reference scenes (the render axes)
    // Called with the name of each axis as it starts (progress); may be empty.
    std::function<void(const std::string&)> progress;
};

struct TradeRun {
    std::vector<TradeAxis> axes;
    std::string size;       // "quick" or "full"
    std::string denormals;  // the floating-point mode the times were measured in
    int threads = 1;        // threads the parallel axes (render, Monte Carlo) used
    double wallSeconds = 0.0;
    // Where it ran (filled by the caller, e.g. from report/build_info.h).
    std::string createdAt, compiler, flags, commit, cpu;
    unsigned hardwareThreads = 0;
};

// Marks each variant of `axis` on the front or names one that dominates it.
void paretoFront(TradeAxis& axis);

// Every axis, measured in this process. Throws std::runtime_error when a reference scene cannot
// be loaded or a timed result fails its check.
TradeRun runTrade(const TradeOptions& options);

// The axes, one group per file (bench/trade_*_axes.cpp).
std::vector<TradeAxis> brdfAxes(TradeSize size);
std::vector<TradeAxis> renderAxes(TradeSize size, const std::string& references);
std::vector<TradeAxis> monteCarloAxes(TradeSize size);
std::vector<TradeAxis> measuredAxes(TradeSize size);

}  // namespace shadecheck::trade
