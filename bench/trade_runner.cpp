#include <tbb/global_control.h>
#include <tbb/info.h>

#include <chrono>
#include <xmmintrin.h>

#include "bench/trade.h"

namespace shadecheck::trade {
namespace {

// The axis groups, with the names of their axes (for --filter before anything is measured).
struct AxisGroup {
    std::vector<std::string> axes;
    std::function<std::vector<TradeAxis>(const TradeOptions&)> run;
};

std::vector<AxisGroup> axisGroups() {
    return {
        {{"fresnel-gold", "fresnel-glass", "fresnel-inside-glass", "blinn-phong-normalization", "pow", "precision", "simd"},
         [](const TradeOptions& o) { return brdfAxes(o.size); }},
        {{"render-path", "render-path-spheres"}, [](const TradeOptions& o) { return renderAxes(o.size, o.references); }},
        {{"albedo-samples", "furnace-samples"}, [](const TradeOptions& o) { return monteCarloAxes(o.size); }},
        {{"table-plain", "table-merl", "sh-order"}, [](const TradeOptions& o) { return measuredAxes(o.size); }},
    };
}

bool wanted(const std::string& axis, const std::string& filter) {
    return filter.empty() || axis.find(filter) != std::string::npos;
}

}  // namespace

TradeRun runTrade(const TradeOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    // IEEE denormals (no flush-to-zero): the times are what code built like shadecheck's pays,
    // including denormal assists where a lobe underflows, and the errors are those of the same code.
    const unsigned csr = _mm_getcsr();
    _mm_setcsr(csr & ~0x8040u);
    TradeRun run;
    run.size = options.size == TradeSize::Quick ? "quick" : "full";
    run.denormals = "IEEE (denormals kept, no flush-to-zero)";
    run.threads = tbb::info::default_concurrency();
    for (const AxisGroup& group : axisGroups()) {
        bool any = false;
        for (const auto& name : group.axes) any = any || wanted(name, options.axisFilter);
        if (!any) continue;
        if (options.progress) options.progress(group.axes.front() + (group.axes.size() > 1 ? " ..." : ""));
        for (TradeAxis& axis : group.run(options)) {
            if (!wanted(axis.name, options.axisFilter)) continue;
            paretoFront(axis);
            run.axes.push_back(std::move(axis));
        }
    }
    _mm_setcsr(csr);
    run.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return run;
}

}  // namespace shadecheck::trade
