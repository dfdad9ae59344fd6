#include "validators/isotropy.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "models/rng.h"
#include "validators/directions.h"
#include "validators/relative_error.h"

namespace shadecheck {
namespace {

Vec3<double> rotateAboutNormal(const Vec3<double>& w, double angle) {
    double c = std::cos(angle), s = std::sin(angle);
    return {c * w.x - s * w.y, s * w.x + c * w.y, w.z};
}

}  // namespace

ValidationResult validateIsotropy(const ModelHandle& model, const ValidatorConfig& config) {
    ValidationResult r;
    r.validator = "isotropy";
    const bool claimsIsotropy = model.info().claims.isotropic;
    r.claimed = claimsIsotropy;
    r.figureName = "worst relative change of f under a rotation about the normal";
    r.threshold = kIsotropyTolerance;
    r.thresholdText = claimsIsotropy ? thresholdText("<=", kIsotropyTolerance, roundingAllowanceText(model.precision()))
                                     : thresholdText(">", kIsotropyTolerance, " (anisotropy must be shown)");

    constexpr PerTier<int> kRandomPairs{2000, 50000};
    const auto pairs = validationPairs(config.seed, kRandomPairs(config.tier), false);
    const double angles[] = {1e-3, 0.5 * kPi<double>, kPi<double>, 2.1};
    const std::vector<Rgb<double>> values = model.evalBatch(pairs);
    double peak = 0.0;
    for (const Rgb<double>& f : values) peak = std::max(peak, maxChannel(f));

    // Each well-conditioned pair turned by a fixed angle and by a random one, evaluated in one batch.
    std::vector<double> turns;
    std::vector<std::pair<Vec3<double>, Vec3<double>>> rotated;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (!wellConditioned(pairs[i])) continue;
        CounterRng rng(config.seed, i);
        for (double angle : {angles[i % 4], 2.0 * kPi<double> * rng.uniform()}) {
            turns.push_back(angle);
            rotated.emplace_back(rotateAboutNormal(pairs[i].first, angle), rotateAboutNormal(pairs[i].second, angle));
        }
    }
    const std::vector<Rgb<double>> rotatedValues = model.evalBatch(rotated);

    double worst = 0.0;
    std::size_t next = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (!wellConditioned(pairs[i])) continue;
        const auto& [wi, wo] = pairs[i];
        const Rgb<double>& f = values[i];
        for (int turn = 0; turn < 2; ++turn, ++next) {
            const double angle = turns[next];
            const auto& [wiRotated, woRotated] = rotated[next];
            const Rgb<double>& g = rotatedValues[next];
            ++r.samples;
            SymmetryExcess excess(model, wi, wo, f, wiRotated, woRotated, g);
            for (int c = 0; c < 3; ++c) {
                double scale = std::max(std::abs(f[c]), std::abs(g[c]));
                double error = 0.0;
                if (!std::isfinite(f[c]) || !std::isfinite(g[c])) error = std::numeric_limits<double>::infinity();
                else if (scale > kIsotropyFloor * peak && scale > 0.0)
                    error = std::abs(f[c] - g[c]) / scale;
                error = excess.of(error, c, kIsotropyTolerance);
                if (error > worst) {
                    worst = error;
                    std::ostringstream what;
                    what << "rotated by " << angle << " rad: f " << f[c] << " -> " << g[c] << " (channel " << c << ")";
                    r.worst = {wi, wo, "", what.str()};
                }
            }
        }
    }
    r.figure = worst;
    bool isotropic = worst <= kIsotropyTolerance;
    if (claimsIsotropy) {
        r.holds = isotropic;
        decide(r);
    } else {
        // The claim is anisotropy: showing it is a pass; finding none is an unexpected pass of
        // the isotropy property (an anisotropic model at an isotropic setting, e.g. αx = αy).
        r.holds = isotropic;
        r.verdict = isotropic ? Verdict::UnexpectedPass : Verdict::Pass;
        if (isotropic) r.notes.push_back("claims anisotropy, but f did not change under rotation");
    }
    return r;
}

}  // namespace shadecheck
