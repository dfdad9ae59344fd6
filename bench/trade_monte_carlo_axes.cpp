// The Monte Carlo trade axes: the sample count of the directional albedo estimate
// (validators/albedo.h) against a deterministic quadrature, and of the white furnace validator
// (validators/furnace.h) against its closed form ρ = 1, with the time per estimate. The error at
// each N is the RMS over independent seeds, so it is the estimator's typical error, not one draw.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "bench/trade.h"
#include "bench/trade_timing.h"
#include "models/cook_torrance.h"
#include "models/kulla_conty.h"
#include "models/rng.h"
#include "validators/albedo.h"
#include "validators/directions.h"
#include "validators/furnace.h"
#include "validators/quadrature.h"

namespace shadecheck::trade {
namespace {

double seconds(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string sampleName(std::uint64_t n) {
    char text[32];
    if (n >= 1000000 && n % 1000000 == 0) std::snprintf(text, sizeof text, "N = %lluM", static_cast<unsigned long long>(n / 1000000));
    else if (n >= 1024 && n % 1024 == 0) std::snprintf(text, sizeof text, "N = %lluKi", static_cast<unsigned long long>(n / 1024));
    else std::snprintf(text, sizeof text, "N = %llu", static_cast<unsigned long long>(n));
    return text;
}

// One sample count's variant: the RMS and the largest of the per-seed errors, and the median and
// spread of the per-seed times.
TradeVariant overSeeds(std::string name, const std::vector<double>& errors, const std::vector<double>& times,
                       std::string check) {
    double sumSquares = 0.0, worst = 0.0;
    for (double e : errors) {
        sumSquares += e * e;
        worst = std::max(worst, e);
    }
    TradeVariant v;
    v.name = std::move(name);
    v.error = std::sqrt(sumSquares / static_cast<double>(errors.size()));
    v.rmsError = v.error;
    v.maxError = worst;
    const Timing t = timingOf(times);
    v.timeNs = t.medianNs;
    v.timeSpread = t.spread;
    v.check = std::move(check);
    return v;
}

TradeAxis albedoAxis(TradeSize size) {
    const ModelHandle model = ModelHandle::make<CookTorranceGgxSmithCorrelatedSchlick>(
        ParameterSet{}.set("alpha", 0.3).set("f0", Rgb<double>(1.0)));
    const double thetaDegrees = 60.0;
    const Vec3<double> wo = directionAtDegrees(thetaDegrees, 0.0);
    auto density = [&](const Vec3<double>& wi) { return wi.z > 0.0 ? model.eval(wi, wo).g * wi.z : 0.0; };
    // The lobe (α = 0.3, about the mirror direction at 60°) is smooth at the scale of a cell of 48²
    // cells of 8² Gauss-Legendre nodes; the coarser 24² rule's difference bounds the quadrature error.
    const GaussLegendreRule rule(8);
    const double reference = integrateCell(density, 0.0, kPi<double> / 2, 0.0, 2 * kPi<double>, 48, rule);
    const double coarse = integrateCell(density, 0.0, kPi<double> / 2, 0.0, 2 * kPi<double>, 24, rule);
    char text[256];
    std::snprintf(text, sizeof text, "the albedo by 384 x 384 point Gauss-Legendre quadrature, %.12f (the 192 x 192 rule differs by %.1e)",
                  reference, std::abs(reference - coarse));
    TradeAxis axis{"albedo-samples",
                   "directional albedo of cook-torrance-ggx-smith-correlated-schlick alpha 0.3, f0 = 1 at theta_o = 60 deg, "
                   "estimated with N importance samples (validators/albedo.h, all threads)",
                   text, "RMS over seeds of the relative error |estimate - quadrature| / quadrature (green channel)",
                   "ns per estimate", {}};
    const std::vector<std::uint64_t> counts = size == TradeSize::Quick
                                                  ? std::vector<std::uint64_t>{256, 4096, 65536}
                                                  : std::vector<std::uint64_t>{256, 1024, 4096, 16384, 65536, 262144, 1048576};
    const int seeds = size == TradeSize::Quick ? 4 : 8;
    for (std::uint64_t n : counts) {
        std::vector<double> errors, times;
        for (int s = 0; s < seeds; ++s) {
            const auto start = std::chrono::steady_clock::now();
            AlbedoPoint p = estimateAlbedo(model, thetaDegrees, 0.0, hashCombine(0xa1bed0, std::uint64_t(s)), n);
            times.push_back(seconds(start) * 1e9);
            double relative = std::abs(p.mean[1] - reference) / reference;
            if (!p.finite || !std::isfinite(relative)) throw std::runtime_error("trade: albedo estimate is not finite");
            errors.push_back(relative);
        }
        axis.variants.push_back(overSeeds(sampleName(n), errors, times, std::to_string(seeds) + " seeds; every estimate finite"));
    }
    return axis;
}

TradeAxis furnaceAxis(TradeSize size) {
    const ModelHandle model = ModelHandle::make<GgxKullaContyModel>(ParameterSet{}.set("alpha", 0.3));
    const std::size_t angles = albedoSweepDegrees(Tier::Quick).size();
    TradeAxis axis{"furnace-samples",
                   "white furnace (validators/furnace.h, quick sweep of " + std::to_string(angles) +
                       " angles) of cook-torrance-ggx-kulla-conty alpha 0.3, N samples per angle, all threads",
                   "the closed form: a lossless model's albedo is 1 at every angle",
                   "RMS over seeds of the validator's figure, max over angles and channels of |albedo - 1| "
                   "(floors at the model's own compensation error)",
                   "ns per furnace validation", {}};
    const std::vector<double> scales = size == TradeSize::Quick ? std::vector<double>{0.01, 0.1, 1.0}
                                                                : std::vector<double>{0.01, 0.03, 0.1, 0.3, 1.0, 3.0};
    const int seeds = size == TradeSize::Quick ? 3 : 6;
    for (double scale : scales) {
        std::vector<double> errors, times;
        std::uint64_t perAngle = 0;
        for (int s = 0; s < seeds; ++s) {
            ValidatorConfig config{.tier = Tier::Quick, .seed = hashCombine(0xf0a1ace, std::uint64_t(s)),
                                   .sampleScale = scale, .lossless = true};
            const auto start = std::chrono::steady_clock::now();
            ValidationResult r = validateFurnace(model, config);
            times.push_back(seconds(start) * 1e9);
            if (!std::isfinite(r.figure)) throw std::runtime_error("trade: furnace figure is not finite");
            errors.push_back(r.figure);
            perAngle = r.samples / angles;
        }
        axis.variants.push_back(overSeeds(sampleName(perAngle), errors, times, std::to_string(seeds) + " seeds; every figure finite"));
    }
    return axis;
}

}  // namespace

std::vector<TradeAxis> monteCarloAxes(TradeSize size) { return {albedoAxis(size), furnaceAxis(size)}; }

}  // namespace shadecheck::trade
