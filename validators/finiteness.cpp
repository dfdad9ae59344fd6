#include "validators/finiteness.h"

#include <cmath>
#include <sstream>

#include "models/rng.h"
#include "validators/directions.h"

namespace shadecheck {
namespace {

bool finiteNonNegative(double x) { return std::isfinite(x) && x >= 0.0; }
bool finiteNonNegative(const Rgb<double>& c) {
    return finiteNonNegative(c.r) && finiteNonNegative(c.g) && finiteNonNegative(c.b);
}

struct Violations {
    std::uint64_t count = 0;
    WorstCase first;
    void add(const Vec3<double>& wi, const Vec3<double>& wo, const std::string& what) {
        if (count++ == 0) first = {wi, wo, "", what};
    }
};

}  // namespace

ValidationResult validateFiniteness(const ModelHandle& model, const ValidatorConfig& config) {
    ValidationResult r;
    r.validator = "finiteness";
    r.claimed = true;
    r.figureName = "violations (non-finite or negative f, pdf, sample)";
    r.thresholdText = "== 0";
    Violations bad;

    // eval and pdf: every pair of the sweep, horizon and below-horizon directions included.
    constexpr PerTier<int> kRandomPairs{1000, 50000}, kRandomSamplesPerWo{64, 2000};
    auto pairs = validationPairs(config.seed, kRandomPairs(config.tier), true);
    for (double c : {-1e-7, -0.3, -1.0})
        for (double c2 : sweepCosines(true)) {
            pairs.emplace_back(directionFromCosine(c, 0.4), directionFromCosine(c2, 2.5));
            pairs.emplace_back(directionFromCosine(c2, 0.4), directionFromCosine(c, 2.5));
        }
    const std::vector<Rgb<double>> values = model.evalBatch(pairs);
    // A sampler known by its samples only has no pdf(wi, wo) to sweep; its samples' densities are
    // checked below.
    const bool pdfKnown = model.info().samplerDensity == SamplerDensity::Function;
    if (!pdfKnown) r.notes.push_back("pdf(wi, wo) not swept: the sampler reports its density only at its samples");
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const auto& [wi, wo] = pairs[k];
        const Rgb<double>& f = values[k];
        if (!finiteNonNegative(f)) {
            std::ostringstream what;
            what << "eval = " << f;
            bad.add(wi, wo, what.str());
        }
        if (!pdfKnown) continue;
        double pdf = model.pdf(wi, wo);
        if (!finiteNonNegative(pdf)) bad.add(wi, wo, "pdf = " + std::to_string(pdf));
    }
    r.samples = (pdfKnown ? 2 : 1) * pairs.size();

    // sample: every sweep wo (horizon included) × random numbers at the ends of [0, 1).
    const double edges[] = {0.0, 0x1.0p-53, 1e-7, 0.25, 0.5, 1.0 - 0x1.0p-24, 1.0 - 0x1.0p-53};
    const int randomPerWo = kRandomSamplesPerWo(config.tier);
    const double roundoff = unitRoundoff(model.precision());
    double worstUnitLengthError = 0.0;  // over the unit samples, in units of u
    for (double cosine : sweepCosines(true)) {
        for (double phi : {0.0, 1.3, 4.0}) {
            Vec3<double> wo = directionFromCosine(cosine, phi);
            std::vector<std::pair<Vec2<double>, double>> inputs;
            for (double a : edges)
                for (double b : edges)
                    for (double l : {0.0, 0.5, 1.0 - 0x1.0p-53}) inputs.push_back({{a, b}, l});
            for (int i = 0; i < randomPerWo; ++i) {
                CounterRng rng(hashCombine(config.seed, hashString("sample")), static_cast<std::uint64_t>(i));
                Vec2<double> u = rng.uniform2<double>();
                inputs.push_back({u, rng.uniform<double>()});
            }
            std::vector<Vec2<double>> us;
            std::vector<double> uLobes;
            for (const auto& [u, uLobe] : inputs) {
                us.push_back(u);
                uLobes.push_back(uLobe);
            }
            const std::vector<std::optional<BrdfSample<double>>> drawn = model.sampleBatch(wo, us, uLobes);
            for (std::size_t k = 0; k < inputs.size(); ++k) {
                const auto& [u, uLobe] = inputs[k];
                const std::optional<BrdfSample<double>>& s = drawn[k];
                ++r.samples;
                if (!s) continue;
                std::ostringstream what;
                what << "sample(u=(" << u.x << ", " << u.y << "), uLobe=" << uLobe << "): ";
                const double unitLengthError = std::abs(length(s->wi) - 1.0) / roundoff;
                const bool unit = std::isfinite(unitLengthError) && unitLengthError <= kUnitLengthRoundings;
                if (unit) worstUnitLengthError = std::max(worstUnitLengthError, unitLengthError);
                if (!unit) bad.add(s->wi, wo, what.str() + "wi not a unit vector");
                else if (!finiteNonNegative(s->pdf) || (!s->isDelta() && !(s->pdf > 0.0)))
                    bad.add(s->wi, wo, what.str() + "pdf = " + std::to_string(s->pdf));
                else if (!finiteNonNegative(s->f) || !finiteNonNegative(s->weight)) {
                    what << "f = " << s->f << " weight = " << s->weight;
                    bad.add(s->wi, wo, what.str());
                }
            }
        }
    }
    r.measures.push_back({"unit-length error: max | |wi| - 1 | / u over the samples (allowed " +
                              std::to_string(static_cast<int>(kUnitLengthRoundings)) + ")",
                          worstUnitLengthError});
    r.figure = static_cast<double>(bad.count);
    r.holds = bad.count == 0;
    if (!r.holds) r.worst = bad.first;
    else r.worst.what = "none";
    decide(r);
    return r;
}

}  // namespace shadecheck
