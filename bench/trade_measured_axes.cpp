// The measured-BRDF trade axes: plain (θi, φi, θo, φo) and MERL half/difference tables of
// several resolutions, looked up by nearest node or multilinear interpolation, and spherical-
// harmonic slices of several orders, each against the analytic model it was built from, with the
// time per lookup (measured/, as in measured/measured_figures.cpp and bench/measured_bench.cpp).
#include <cmath>
#include <cstdio>
#include <functional>

#include "bench/trade.h"
#include "bench/trade_timing.h"
#include "measured/gonioreflectometer.h"
#include "measured/merl_brdf.h"
#include "measured/spherical_harmonics.h"
#include "models/blinn_phong.h"
#include "models/cook_torrance.h"
#include "models/phong.h"
#include "models/rng.h"

namespace shadecheck::trade {
namespace {

constexpr double kDegree = kPi<double> / 180.0;

// 4096 pairs with θi, θo ≤ 60°, uniform in cosθ on that cap (inside every table's range).
struct CapPairs {
    std::vector<Vec3<double>> wi, wo;
    CapPairs() {
        for (std::uint64_t k = 0; k < 4096; ++k) {
            CounterRng rng(0x7ab1e, k);
            auto direction = [&rng]() {
                double mu = 0.5 + 0.5 * rng.uniform();
                return sphericalDirection(std::sqrt(1.0 - mu * mu), mu, 2.0 * kPi<double> * rng.uniform());
            };
            wi.push_back(direction());
            wo.push_back(direction());
        }
    }
};

using Lookup = std::function<double(const Vec3<double>&, const Vec3<double>&)>;

// Relative RMS error sqrt(Σ(lookup − f)²/Σf²) and max absolute error of the red channel over the
// pairs, and the median time per lookup.
TradeVariant measureLookup(const std::string& name, const CapPairs& pairs, const ModelHandle& model, const Lookup& lookup,
                           int repeats, double bytes) {
    double sumSquares = 0.0, sumReference = 0.0, worst = 0.0;
    for (std::size_t k = 0; k < pairs.wi.size(); ++k) {
        double f = model.eval(pairs.wi[k], pairs.wo[k]).r;
        double d = lookup(pairs.wi[k], pairs.wo[k]) - f;
        sumSquares += d * d;
        sumReference += f * f;
        worst = std::max(worst, std::abs(d));
    }
    volatile double sink = 0.0;
    Timing t = timeMedian(
        [&] {
            double sum = 0.0;
            for (std::size_t k = 0; k < pairs.wi.size(); ++k) sum += lookup(pairs.wi[k], pairs.wo[k]);
            sink = sink + sum;
        },
        static_cast<double>(pairs.wi.size()), repeats);
    TradeVariant v;
    v.name = name;
    v.error = std::sqrt(sumSquares / sumReference);
    v.rmsError = v.error;
    v.maxError = worst;
    v.timeNs = t.medianNs;
    v.timeSpread = t.spread;
    char text[96];
    std::snprintf(text, sizeof text, "%.3g MiB; lookups summed into a volatile", bytes / (1 << 20));
    v.check = text;
    if (!std::isfinite(v.error)) throw std::runtime_error("trade: lookup '" + name + "' is not finite");
    return v;
}

constexpr const char* kTableMetric =
    "relative RMS error sqrt(sum (lookup - f)^2 / sum f^2), red channel, 4096 pairs with theta_i, theta_o <= 60 deg";

TradeAxis plainTableAxis(TradeSize size, const CapPairs& pairs, int repeats) {
    const ModelHandle model =
        ModelHandle::make<BlinnPhong>(ParameterSet{}.set("ks", Rgb<double>(0.5, 0.3, 0.2)).set("ke", 8.0));
    TradeAxis axis{"table-plain",
                   "blinn-phong ks 0.5 ke 8 tabulated on a plain (theta_i, phi_i, theta_o, phi_o) grid to 75 deg "
                   "(measured/tabulated_brdf.h), n theta nodes and 4(n-1) phi nodes",
                   "the analytic model (double)", kTableMetric, "ns per lookup", {}};
    axis.variants.push_back(measureLookup("analytic (double)", pairs, model,
                                          [&](const Vec3<double>& wi, const Vec3<double>& wo) { return model.eval(wi, wo).r; },
                                          repeats, 0.0));
    const std::vector<std::size_t> nodes = size == TradeSize::Quick ? std::vector<std::size_t>{4, 7}
                                                                    : std::vector<std::size_t>{4, 7, 13, 19};
    for (std::size_t n : nodes) {
        TabulatedBrdf table = measureBrdf(model, {AngleGrid::uniform(n, 4 * (n - 1), 75.0 * kDegree)});
        for (Interpolation interpolation : {Interpolation::Nearest, Interpolation::Multilinear})
            axis.variants.push_back(measureLookup(
                std::to_string(n) + " theta nodes, " + toString(interpolation), pairs, model,
                [&](const Vec3<double>& wi, const Vec3<double>& wo) { return table.lookup(wi, wo, interpolation).r; },
                repeats, static_cast<double>(table.memoryBytes())));
    }
    return axis;
}

TradeAxis merlTableAxis(TradeSize size, const CapPairs& pairs, int repeats) {
    const ModelHandle model = ModelHandle::make<CookTorranceGgxSmithCorrelatedSchlick>(
        ParameterSet{}.set("alpha", 0.5).set("f0", Rgb<double>(0.9, 0.6, 0.3)));
    TradeAxis axis{"table-merl",
                   "cook-torrance-ggx-smith-correlated-schlick alpha 0.5 f0 0.9,0.6,0.3 in the MERL half/difference layout "
                   "(measured/merl_brdf.h), n x n x 2n bins (90 x 90 x 180 is MERL's own)",
                   "the analytic model (double)", kTableMetric, "ns per lookup", {}};
    axis.variants.push_back(measureLookup("analytic (double)", pairs, model,
                                          [&](const Vec3<double>& wi, const Vec3<double>& wo) { return model.eval(wi, wo).r; },
                                          repeats, 0.0));
    const std::vector<int> dims = size == TradeSize::Quick ? std::vector<int>{12, 24} : std::vector<int>{12, 24, 48, 90};
    for (int n : dims) {
        MerlBrdf table = MerlBrdf::synthesize(model, {n, n, 2 * n});
        for (Interpolation interpolation : {Interpolation::Nearest, Interpolation::Multilinear})
            axis.variants.push_back(measureLookup(
                std::to_string(n) + "x" + std::to_string(n) + "x" + std::to_string(2 * n) + ", " + toString(interpolation),
                pairs, model,
                [&](const Vec3<double>& wi, const Vec3<double>& wo) { return table.lookup(wi, wo, interpolation).r; },
                repeats, static_cast<double>(table.memoryBytes())));
    }
    return axis;
}

TradeAxis shOrderAxis(TradeSize size, int repeats) {
    const ModelHandle model =
        ModelHandle::make<PhongNormalized>(ParameterSet{}.set("ks", Rgb<double>(0.8)).set("ke", 16.0));
    const Vec3<double> wo = sphericalDirection(30.0 * kDegree, 0.0);
    auto slice = [&](const Vec3<double>& wi) { return wi.z > 0.0 ? model.eval(wi, wo).r * wi.z : 0.0; };
    const int thetaNodes = 64, phiNodes = 128;
    const double normSquared = sphereNormSquared(slice, thetaNodes, phiNodes);
    TradeAxis axis{"sh-order",
                   "the BRDF slice f cos(theta_i) of phong-normalized ks 0.8 ke 16 at theta_o = 30 deg as spherical "
                   "harmonics of band limit L (measured/spherical_harmonics.h), reconstructed at wi",
                   "the slice itself (64 x 128 node quadrature of its norm)",
                   "relative L2 truncation error sqrt(1 - sum c^2 / |g|^2) (Parseval)", "ns per reconstruction", {}};
    const std::vector<int> orders = size == TradeSize::Quick ? std::vector<int>{2, 4, 8} : std::vector<int>{2, 4, 8, 12, 16, 24};
    const std::vector<double> all = projectBrdfSlice(model, wo, 0, orders.back(), thetaNodes, phiNodes);
    const std::vector<double> errors = truncationErrors(all, normSquared, false);
    const CapPairs pairs;
    for (int order : orders) {
        const std::vector<double> c(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(shCount(order)));
        volatile double sink = 0.0;
        Timing t = timeMedian(
            [&] {
                double sum = 0.0;
                for (const auto& wi : pairs.wi) sum += shEvaluate(c, wi);
                sink = sink + sum;
            },
            static_cast<double>(pairs.wi.size()), repeats);
        TradeVariant v;
        v.name = "L = " + std::to_string(order) + " (" + std::to_string(shCount(order)) + " coefficients)";
        v.error = errors[static_cast<std::size_t>(order)];
        v.timeNs = t.medianNs;
        v.timeSpread = t.spread;
        v.check = "reconstructions summed into a volatile";
        axis.variants.push_back(v);
    }
    return axis;
}

}  // namespace

std::vector<TradeAxis> measuredAxes(TradeSize size) {
    const CapPairs pairs;
    const int repeats = size == TradeSize::Quick ? 3 : 9;
    return {plainTableAxis(size, pairs, repeats), merlTableAxis(size, pairs, repeats), shOrderAxis(size, repeats)};
}

}  // namespace shadecheck::trade
