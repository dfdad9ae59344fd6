#include "bench/trade_eval.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "bench/trade_timing.h"
#include "models/frame.h"
#include "models/rng.h"
#include "models/warps.h"

namespace shadecheck::trade {
namespace {

constexpr long double kDegree = 3.14159265358979323846264338327950288L / 180.0L;

// A direction rounded to float, held exactly in long double.
Vec3<long double> floatExact(const Vec3<double>& w) {
    return {static_cast<long double>(static_cast<float>(w.x)), static_cast<long double>(static_cast<float>(w.y)),
            static_cast<long double>(static_cast<float>(w.z))};
}

std::vector<long double> referenceValues(const DirectionPairs& pairs, std::size_t stride,
                                         const ReferenceFunction& reference) {
    std::vector<long double> values;
    for (std::size_t i = 0; i < pairs.size(); i += stride) values.push_back(reference(pairs.wi[i], pairs.wo[i]));
    return values;
}

// ULP of float at |r| (r floored at kRelativeFloor): the spacing of floats of |r|'s binade.
long double floatUlp(long double r) {
    float f = static_cast<float>(std::max(std::abs(r), kRelativeFloor));
    return static_cast<long double>(std::nextafter(f, std::numeric_limits<float>::infinity()) - f);
}

}  // namespace

DirectionPairs gridPairs(TradeSize size) {
    std::vector<double> thetas = size == TradeSize::Quick
                                     ? std::vector<double>{0, 20, 40, 60, 75, 85, 88, 89.5, 89.9, 89.99}
                                     : std::vector<double>{0, 10, 20, 30, 40, 50, 60, 70, 80, 85, 88, 89.5, 89.9, 89.99};
    std::vector<Vec3<long double>> directions;
    for (double theta : thetas)
        for (int phi = 0; phi < 360; phi += 45) {
            if (theta == 0 && phi > 0) continue;  // one normal direction
            long double t = static_cast<long double>(theta) * kDegree, p = static_cast<long double>(phi) * kDegree;
            directions.push_back(floatExact(vecCast<double>(sphericalDirection(t, p))));
        }
    DirectionPairs pairs;
    for (const auto& wi : directions)
        for (const auto& wo : directions) {
            pairs.wi.push_back(wi);
            pairs.wo.push_back(wo);
        }
    return pairs;
}

DirectionPairs randomPairs(std::size_t n) {
    DirectionPairs pairs;
    for (std::size_t i = 0; i < n; ++i) {
        CounterRng rng(0x7ade, i);
        pairs.wi.push_back(floatExact(sampleUniformHemisphere(rng.uniform2<double>())));
        pairs.wo.push_back(floatExact(sampleUniformHemisphere(rng.uniform2<double>())));
    }
    return pairs;
}

EvalBench::EvalBench(TradeSize size, const ReferenceFunction& reference)
    : grid(gridPairs(size)),
      // Quick: 4 Ki pairs (in L1/L2); full: 64 Ki pairs (1.5 MiB of float inputs, streamed from L2/L3).
      timed(randomPairs(size == TradeSize::Quick ? 4096 : 65536)),
      gridReference(referenceValues(grid, 1, reference)),
      timedReference(referenceValues(timed, kCheckStride, reference)),
      repeats(size == TradeSize::Quick ? 3 : 15) {}

ErrorFigures errorFigures(const std::vector<long double>& values, const std::vector<long double>& reference) {
    ErrorFigures e;
    long double sumSquares = 0.0L;
    for (std::size_t i = 0; i < values.size(); ++i) {
        long double difference = std::abs(values[i] - reference[i]);
        long double relative = difference / std::max(std::abs(reference[i]), kRelativeFloor);
        long double ulps = difference / floatUlp(reference[i]);
        if (!std::isfinite(values[i])) relative = ulps = std::numeric_limits<long double>::infinity();
        if (relative > e.maxRelative || (i == 0 && relative != relative)) e.worst = i;
        e.maxRelative = std::max(e.maxRelative, static_cast<double>(relative));
        e.maxUlps = std::max(e.maxUlps, static_cast<double>(ulps));
        sumSquares += relative * relative;
    }
    e.rmsRelative = values.empty() ? 0.0 : static_cast<double>(std::sqrt(sumSquares / static_cast<long double>(values.size())));
    return e;
}

std::string describePair(const Vec3<long double>& wi, const Vec3<long double>& wo) {
    auto angles = [](const Vec3<long double>& w) {
        double theta = static_cast<double>(std::acos(std::clamp(w.z, -1.0L, 1.0L)) / kDegree);
        double phi = static_cast<double>(std::atan2(w.y, w.x) / kDegree);
        char text[64];
        std::snprintf(text, sizeof text, "theta %.4g deg, phi %.4g deg", theta, phi < 0 ? phi + 360.0 : phi);
        return std::string(text);
    };
    return "wi " + angles(wi) + "; wo " + angles(wo);
}

template <typename T>
TradeVariant measureEval(const std::string& name, const EvalBench& bench, const EvalKernel<T>& kernel) {
    TradeVariant v;
    v.name = name;
    {
        SoaPairs<T> grid(bench.grid);
        AlignedArray<T> out(grid.paddedSize());
        kernel(grid.view(), out.data(), grid.paddedSize());
        std::vector<long double> values(grid.size());
        for (std::size_t i = 0; i < grid.size(); ++i) values[i] = static_cast<long double>(out[i]);
        ErrorFigures e = errorFigures(values, bench.gridReference);
        v.error = e.maxRelative;
        v.errorUlps = e.maxUlps;
        v.rmsError = e.rmsRelative;
        v.worstCase = describePair(bench.grid.wi[e.worst], bench.grid.wo[e.worst]);
    }
    SoaPairs<T> timed(bench.timed);
    AlignedArray<T> out(timed.paddedSize());
    const SoaView<T> in = timed.view();
    Timing t = timeMedian([&] { kernel(in, out.data(), timed.paddedSize()); }, static_cast<double>(timed.paddedSize()),
                          bench.repeats);
    v.timeNs = t.medianNs;
    v.timeSpread = t.spread;
    // The timed results are the right numbers: every kCheckStride-th one against the reference.
    std::vector<long double> checked;
    for (std::size_t i = 0; i < timed.size(); i += kCheckStride) checked.push_back(static_cast<long double>(out[i]));
    ErrorFigures c = errorFigures(checked, bench.timedReference);
    if (!std::isfinite(c.maxRelative))
        throw std::runtime_error("trade: variant '" + name + "' gave a non-finite value on the timed inputs");
    char text[128];
    std::snprintf(text, sizeof text, "%zu of the timed results: max relative error %.3g", checked.size(), c.maxRelative);
    v.check = text;
    return v;
}

template TradeVariant measureEval<float>(const std::string&, const EvalBench&, const EvalKernel<float>&);
template TradeVariant measureEval<double>(const std::string&, const EvalBench&, const EvalKernel<double>&);
template TradeVariant measureEval<long double>(const std::string&, const EvalBench&, const EvalKernel<long double>&);

}  // namespace shadecheck::trade
