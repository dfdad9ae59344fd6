#include "validators/furnace.h"

#include <cmath>
#include <sstream>

#include "models/rng.h"
#include "validators/albedo.h"
#include "validators/statistics.h"

namespace shadecheck {

ValidationResult validateFurnace(const ModelHandle& model, const ValidatorConfig& config) {
    ValidationResult r;
    r.validator = "furnace";
    r.claimed = true;
    const std::vector<double> thetas = albedoSweepDegrees(config.tier);
    // The loss curve of a lossy configuration is a report, not a gate: a tenth (full tier) or a
    // twentieth (quick) of the samples.
    constexpr PerTier<double> kWeightsPerAngle{40000.0, 400000.0}, kLossyReduction{20.0, 10.0};
    double base = kWeightsPerAngle(config.tier);
    if (!config.lossless) base /= kLossyReduction(config.tier);
    const std::uint64_t perAngle = static_cast<std::uint64_t>(base * config.sampleScale);
    const double alphaTest = sidakLevel(kFurnaceSignificance, static_cast<int>(thetas.size() * 3));

    Curve loss{"loss", "theta_o (deg)", "energy lost 1 - albedo (min over channels)", {}, {}, {}, {}};
    bool holds = true, finite = true;
    double worstDeviation = 0.0, maxLoss = -1e300;
    for (std::size_t i = 0; i < thetas.size(); ++i) {
        AlbedoPoint p = estimateAlbedo(model, thetas[i], 0.0, hashCombine(config.seed, i), perAngle);
        r.samples += p.samples;
        finite = finite && p.finite;
        double minLoss = 1e300, lowest = 0, highest = 0;
        for (int c = 0; c < 3; ++c) {
            MeanBound b = normalBound(p.sum[c], p.sumSquares[c], p.samples, alphaTest);
            double deviation = std::abs(b.mean - 1.0);
            double allowed = (b.upper - b.mean) + furnaceRoundingSlack(model.precision(), p.samples);
            if (config.lossless && !(deviation <= allowed)) holds = false;
            if (config.lossless && (deviation > worstDeviation || !std::isfinite(deviation))) {
                worstDeviation = deviation;
                r.worst.wo = p.wo;
                std::ostringstream what;
                what << "albedo " << b.mean << " +- " << b.standardError << " (channel " << c
                     << ") at theta_o=" << thetas[i] << " deg; allowed deviation " << allowed;
                r.worst.what = what.str();
            }
            if (1.0 - b.mean < minLoss) {
                minLoss = 1.0 - b.mean;
                lowest = 1.0 - b.upper;
                highest = 1.0 - b.lower;
            }
        }
        loss.x.push_back(thetas[i]);
        loss.y.push_back(minLoss);
        loss.lower.push_back(lowest);
        loss.upper.push_back(highest);
        if (!config.lossless && minLoss > maxLoss) {
            maxLoss = minLoss;
            r.worst.wo = p.wo;
            r.worst.what = "largest loss at theta_o=" + std::to_string(thetas[i]) + " deg";
        }
    }
    r.curves.push_back(loss);
    if (!finite) {
        holds = false;
        r.notes.push_back("a sample weight was not finite");
    }
    if (config.lossless) {
        r.figureName = "max |albedo - 1| over theta_o (lossless preset)";
        r.figure = worstDeviation;
        std::ostringstream text;
        text << "within the confidence bound (Sidak-corrected " << kFurnaceSignificance << ") + " << kFurnaceRoundings
             << "u (" << toString(model.precision()) << ") + n·2^-53 rounding";
        r.thresholdText = text.str();
        r.threshold = kFurnaceSignificance;
        r.holds = holds;
        r.statisticalFailure = finite && !holds;
    } else {
        r.figureName = "max energy loss 1 - albedo over theta_o (report only: preset is not lossless)";
        r.figure = maxLoss;
        r.thresholdText = "report only";
        r.holds = finite;
    }
    double lossAtNormal = loss.y.front(), lossAtGrazing = loss.y.back();
    r.measures.push_back({"loss at normal incidence", lossAtNormal});
    r.measures.push_back({"loss at the most grazing angle", lossAtGrazing});
    decide(r);
    return r;
}

}  // namespace shadecheck
