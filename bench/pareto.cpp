#include "bench/trade.h"

namespace shadecheck::trade {

namespace {

// a dominates b when a is no worse in both error and time and strictly better in one. A NaN
// error or time never dominates and is dominated by any finite variant.
bool dominates(const TradeVariant& a, const TradeVariant& b) {
    auto noWorse = [](double x, double y) { return x <= y || (y != y && x == x); };
    auto better = [](double x, double y) { return x < y || (y != y && x == x); };
    return noWorse(a.error, b.error) && noWorse(a.timeNs, b.timeNs) &&
           (better(a.error, b.error) || better(a.timeNs, b.timeNs));
}

}  // namespace

void paretoFront(TradeAxis& axis) {
    for (auto& v : axis.variants) {
        v.onFront = true;
        v.dominatedBy.clear();
        // Name the dominating variant with the smallest time: the one to use instead.
        const TradeVariant* best = nullptr;
        for (const auto& w : axis.variants)
            if (&w != &v && dominates(w, v) && (!best || w.timeNs < best->timeNs)) best = &w;
        if (best) {
            v.onFront = false;
            v.dominatedBy = best->name;
        }
    }
}

}  // namespace shadecheck::trade
