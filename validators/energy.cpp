#include "validators/energy.h"

#include <cmath>
#include <sstream>

#include "models/rng.h"
#include "validators/albedo.h"
#include "validators/statistics.h"

namespace shadecheck {

ValidationResult validateEnergy(const ModelHandle& model, const ValidatorConfig& config) {
    ValidationResult r;
    r.validator = "energy";
    r.claimed = model.info().claims.energyConserving;
    r.figureName = "max directional albedo (lower confidence bound decides)";
    r.threshold = energyThreshold(model.precision());
    r.thresholdText = thresholdText("lower bound <=", r.threshold);

    const std::vector<double> thetas = albedoSweepDegrees(config.tier);
    std::vector<double> phis = {0.0};
    if (!model.info().claims.isotropic) phis = {0.0, 45.0, 90.0, 135.0};
    // Quick tier: 2e4 weights per angle on the typical preset, 5e3 elsewhere (the bound is
    // derived from the samples either way; fewer samples only widen it); full tier: 4e5.
    constexpr PerTier<double> kWeightsPerAngle{5000.0, 400000.0}, kStrictWeightsPerAngle{20000.0, 400000.0};
    const double perAngleBase = (config.strict ? kStrictWeightsPerAngle : kWeightsPerAngle)(config.tier);
    const std::uint64_t perAngle = static_cast<std::uint64_t>(perAngleBase * config.sampleScale);
    const int tests = static_cast<int>(thetas.size() * phis.size() * 3);
    // One-sided per test: P(lower bound > true albedo) = alphaTest/2 with the two-sided bound.
    const double alphaTest = 2.0 * sidakLevel(kEnergySignificance, tests);

    bool holds = true, finite = true;
    double worstAlbedo = -1.0, worstLower = -1.0;
    for (std::size_t j = 0; j < phis.size(); ++j) {
        Curve curve{"albedo", "theta_o (deg)", "directional albedo (max channel)", {}, {}, {}, {}};
        if (phis.size() > 1) curve.name += " phi_o=" + std::to_string(static_cast<int>(phis[j]));
        for (std::size_t i = 0; i < thetas.size(); ++i) {
            std::uint64_t seed = hashCombine(config.seed, i * 16 + j);
            AlbedoPoint p = estimateAlbedo(model, thetas[i], phis[j], seed, perAngle);
            r.samples += p.samples;
            finite = finite && p.finite;
            int maxChannel = 0;
            MeanBound best;
            for (int c = 0; c < 3; ++c) {
                MeanBound b = normalBound(p.sum[c], p.sumSquares[c], p.samples, alphaTest);
                if (c == 0 || b.mean > best.mean) {
                    best = b;
                    maxChannel = c;
                }
                if (b.lower > r.threshold) holds = false;
                if (b.lower > worstLower) worstLower = b.lower;
            }
            curve.x.push_back(thetas[i]);
            curve.y.push_back(best.mean);
            curve.lower.push_back(best.lower);
            curve.upper.push_back(best.upper);
            if (best.mean > worstAlbedo || !std::isfinite(best.mean)) {
                worstAlbedo = best.mean;
                r.worst.wo = p.wo;
                std::ostringstream what;
                what << "albedo " << best.mean << " +- " << best.standardError << " (channel " << maxChannel
                     << ") at theta_o=" << thetas[i] << " deg";
                r.worst.what = what.str();
            }
        }
        r.curves.push_back(curve);
    }
    if (!finite) {
        holds = false;
        r.notes.push_back("a sample weight was not finite: the albedo is undefined");
    }
    r.figure = worstAlbedo;
    r.holds = holds;
    r.statisticalFailure = finite && !holds;
    r.measures.push_back({"worst albedo", worstAlbedo});
    r.measures.push_back({"worst lower confidence bound", worstLower});
    r.measures.push_back({"samples per angle", static_cast<double>(perAngle)});
    decide(r);
    return r;
}

}  // namespace shadecheck
