#include "validators/reciprocity.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "validators/directions.h"
#include "validators/relative_error.h"

namespace shadecheck {

ValidationResult validateReciprocity(const ModelHandle& model, const ValidatorConfig& config) {
    ValidationResult r;
    r.validator = "reciprocity";
    r.claimed = model.info().claims.reciprocal;
    r.figureName = "worst relative error |f(wi,wo) - f(wo,wi)| / max";
    r.threshold = kReciprocityTolerance;
    r.thresholdText = thresholdText("<=", kReciprocityTolerance, roundingAllowanceText(model.precision()));
    constexpr PerTier<int> kRandomPairs{4000, 100000};
    const int randomPairs = kRandomPairs(config.tier);
    const auto pairs = validationPairs(config.seed, static_cast<int>(randomPairs * config.sampleScale), false);
    r.samples = pairs.size();

    // Both directions of every pair, each in one batch.
    std::vector<std::pair<Vec3<double>, Vec3<double>>> swapped;
    swapped.reserve(pairs.size());
    for (const auto& [wi, wo] : pairs) swapped.emplace_back(wo, wi);
    const std::vector<Rgb<double>> forwards = model.evalBatch(pairs), backwards = model.evalBatch(swapped);
    std::vector<std::pair<Rgb<double>, Rgb<double>>> values;
    values.reserve(pairs.size());
    double peak = 0.0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const Rgb<double>& forward = forwards[i];
        const Rgb<double>& backward = backwards[i];
        values.emplace_back(forward, backward);
        for (int c = 0; c < 3; ++c)
            if (std::isfinite(forward[c]) && std::isfinite(backward[c]))
                peak = std::max({peak, std::abs(forward[c]), std::abs(backward[c])});
    }

    double worstError = 0.0, worstRatio = 1.0, worstIllConditioned = 0.0;
    std::size_t worstIndex = 0, compared = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const bool gated = wellConditioned(pairs[i]);
        const auto& [wi, wo] = pairs[i];
        SymmetryExcess excess(model, wi, wo, values[i].first, wo, wi, values[i].second);
        for (int c = 0; c < 3; ++c) {
            double a = values[i].first[c], b = values[i].second[c];
            double scale = std::max(std::abs(a), std::abs(b));
            double error = 0.0, ratio = 1.0;
            if (!std::isfinite(a) || !std::isfinite(b)) {
                error = std::numeric_limits<double>::infinity();
                ratio = error;
            } else {
                if (scale <= kReciprocityFloor * peak || scale == 0.0) continue;
                error = std::abs(a - b) / scale;
                double small = std::min(std::abs(a), std::abs(b));
                ratio = small > 0.0 ? scale / small : std::numeric_limits<double>::infinity();
            }
            if (!gated) {
                worstIllConditioned = std::max(worstIllConditioned, error);
                continue;
            }
            ++compared;
            error = excess.of(error, c, kReciprocityTolerance);
            if (error > worstError) {
                worstError = error;
                worstIndex = i;
            }
            worstRatio = std::max(worstRatio, ratio);
        }
    }
    r.figure = worstError;
    r.holds = worstError <= kReciprocityTolerance;
    r.worst.wi = pairs[worstIndex].first;
    r.worst.wo = pairs[worstIndex].second;
    std::ostringstream what;
    what << "f(wi,wo)=" << values[worstIndex].first << " f(wo,wi)=" << values[worstIndex].second;
    r.worst.what = what.str();
    r.measures.push_back({"worst ratio max/min of f(wi,wo), f(wo,wi)", worstRatio});
    r.measures.push_back({"pairs compared (channels)", static_cast<double>(compared)});
    r.measures.push_back({"worst relative error where |wi + wo| < 1e-3 (conditioning, not gated)",
                          worstIllConditioned});
    decide(r);
    return r;
}

}  // namespace shadecheck
