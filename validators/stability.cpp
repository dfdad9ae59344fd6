#include "validators/stability.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "models/rng.h"
#include "validators/directions.h"

namespace shadecheck {
namespace {

double ulpError(long double value, long double reference, int mantissaBits, int minExponent) {
    if (std::isnan(value) || std::isnan(reference)) return std::numeric_limits<double>::infinity();
    if (value == reference) return 0.0;
    if (std::isinf(value) || std::isinf(reference)) return std::numeric_limits<double>::infinity();
    long double magnitude = std::abs(reference);
    int exponent = magnitude > 0 ? std::max(std::ilogb(magnitude), minExponent) : minExponent;
    long double spacing = std::ldexp(1.0L, exponent - mantissaBits);
    return static_cast<double>(std::abs(value - reference) / spacing);
}

// Rounds a direction to float so every precision evaluates exactly the same input.
Vec3<long double> exactInFloat(const Vec3<double>& w) { return vecCast<long double>(vecCast<float>(w)); }

struct Input {
    Vec3<long double> wi, wo;
    const char* sweep;
};

std::vector<Input> extremeInputs(std::uint64_t seed, Tier tier) {
    std::vector<Input> inputs;
    auto add = [&](const Vec3<double>& wi, const Vec3<double>& wo, const char* sweep) {
        inputs.push_back({exactInFloat(wi), exactInFloat(wo), sweep});
    };
    const std::vector<double> cosines = sweepCosines(true);
    const Vec3<double> normal{0, 0, 1};
    for (double c : cosines) {
        for (double phi : {0.0, 0.9, 2.6, 4.0}) {
            Vec3<double> w = directionFromCosine(c, phi);
            add(w, w, "wi = wo");
            add(reflectAboutNormal(w), w, "wi mirrored");
            add(normal, w, "wi at the normal");
            add(w, normal, "wo at the normal");
            for (double c2 : cosines) add(directionFromCosine(c2, phi + 1.7), w, "grazing grid");
        }
    }
    add(normal, normal, "exact normal incidence");
    // Near-degenerate half vectors: both directions at the horizon, almost opposite.
    for (double c : {1e-2, 1e-4, 1e-6, 1e-7, 0.0})
        for (double delta : {1e-1, 1e-3, 1e-5, 1e-7, 0.0}) {
            Vec3<double> wi = directionFromCosine(c, 0.0), wo = directionFromCosine(c, kPi<double> - delta);
            add(wi, wo, "near-degenerate half vector");
        }
    // Tiny tilts off the mirror direction, where sharp lobes are steepest.
    constexpr PerTier<int> kMirrorTilts{2000, 20000};
    const int random = kMirrorTilts(tier);
    for (int i = 0; i < random; ++i) {
        CounterRng rng(seed, static_cast<std::uint64_t>(i));
        Vec3<double> wo = directionFromCosine(std::pow(10.0, -7.0 * rng.uniform()), 2.0 * kPi<double> * rng.uniform());
        double tilt = std::pow(10.0, -7.0 + 6.5 * rng.uniform());
        Frame<double> frame = Frame<double>::fromNormal(reflectAboutNormal(wo));
        Vec3<double> wi = frame.toWorld(sphericalDirection(tilt, 2.0 * kPi<double> * rng.uniform()));
        if (wi.z > 0.0) add(normalize(wi), wo, "tilt off the mirror");
        Vec3<double> a = directionFromCosine(1.0 - rng.uniform(), 2.0 * kPi<double> * rng.uniform());
        Vec3<double> b = directionFromCosine(1.0 - rng.uniform(), 2.0 * kPi<double> * rng.uniform());
        add(a, b, "random pair");
    }
    return inputs;
}

bool finiteNonNegative(long double x) { return std::isfinite(x) && x >= 0; }

}  // namespace

double floatUlpError(long double value, long double reference) {
    return ulpError(value, reference, 23, std::numeric_limits<float>::min_exponent - 1);
}

double doubleUlpError(long double value, long double reference) {
    return ulpError(value, reference, 52, std::numeric_limits<double>::min_exponent - 1);
}

ValidationResult validateStability(const ModelHandle& model, const ValidatorConfig& config) {
    ValidationResult r;
    r.validator = "stability";
    r.claimed = true;
    r.figureName = "violations at the extremes (non-finite or negative in any precision)";
    r.thresholdText = "== 0; float ULP error vs long double reported";
    // A plugin or a table may evaluate in double only: its outputs are still checked for
    // finiteness and sign, but there is no float/long double pair to compare in ULPs.
    const bool hasFloat = model.hasPrecision(Precision::Float);
    const bool hasDouble = model.hasPrecision(Precision::Double);
    const bool hasReference = model.hasPrecision(Precision::LongDouble);
    if (!hasFloat && !hasDouble && !hasReference) {
        r.verdict = Verdict::Error;
        r.message = "the model has no instantiation to evaluate";
        return r;
    }
    const bool compareUlps = hasFloat && hasReference;
    if (!compareUlps) r.notes.push_back("no float and long double instantiations: finiteness and sign only, no ULP error");

    const std::vector<Input> inputs = extremeInputs(config.seed, config.tier);
    r.samples = inputs.size();
    std::uint64_t violations = 0;
    double maxFloatUlp = 0.0, maxDoubleUlp = 0.0, maxTypicalUlp = 0.0, maxSubnormalUlp = 0.0;
    WorstCase worstUlp;
    // ULP histogram bins: ≤ 0.5 (correctly rounded), ≤ 1, ≤ 4, ≤ 16, ≤ 256, ≤ 65536, more.
    const double edges[] = {0.5, 1.0, 4.0, 16.0, 256.0, 65536.0};
    std::vector<double> histogram(7, 0.0);
    for (const Input& in : inputs) {
        const bool present[] = {hasFloat, hasDouble, hasReference};
        Rgb<long double> single = hasFloat ? model.evalAt(Precision::Float, in.wi, in.wo) : Rgb<long double>();
        Rgb<long double> dbl = hasDouble ? model.evalAt(Precision::Double, in.wi, in.wo) : Rgb<long double>();
        Rgb<long double> reference = hasReference ? model.evalAt(Precision::LongDouble, in.wi, in.wo) : Rgb<long double>();
        for (int c = 0; c < 3; ++c) {
            const long double values[] = {single[c], dbl[c], reference[c]};
            for (int k = 0; k < 3; ++k) {
                if (present[k] && !finiteNonNegative(values[k])) {
                    if (violations++ == 0) {
                        std::ostringstream what;
                        what << in.sweep << ": " << toString(static_cast<Precision>(k)) << " eval = "
                             << static_cast<double>(values[k]) << " (channel " << c << ")";
                        r.worst = {vecCast<double>(in.wi), vecCast<double>(in.wo), "", what.str()};
                    }
                }
            }
            if (!compareUlps || !std::isfinite(reference[c])) continue;
            double ulp = floatUlpError(single[c], reference[c]);
            if (hasDouble) maxDoubleUlp = std::max(maxDoubleUlp, doubleUlpError(dbl[c], reference[c]));
            int bin = 0;
            while (bin < 6 && ulp > edges[bin]) ++bin;
            histogram[bin] += 1.0;
            if (std::string_view(in.sweep) == "random pair") maxTypicalUlp = std::max(maxTypicalUlp, ulp);
            // Below float's normal range the float result has lost precision to underflow:
            // counted apart, so the headline figure is about the formula, not about subnormals.
            if (std::abs(reference[c]) < std::numeric_limits<float>::min()) {
                maxSubnormalUlp = std::max(maxSubnormalUlp, ulp);
                continue;
            }
            if (ulp > maxFloatUlp) {
                maxFloatUlp = ulp;
                std::ostringstream what;
                what << in.sweep << ": float " << static_cast<double>(single[c]) << " vs long double "
                     << static_cast<double>(reference[c]) << " (channel " << c << ")";
                worstUlp = {vecCast<double>(in.wi), vecCast<double>(in.wo), "", what.str()};
            }
        }
    }
    r.figure = static_cast<double>(violations);
    r.holds = violations == 0;
    if (r.holds) r.worst = worstUlp;
    r.measures.push_back({"max float ULP error vs long double (normal range)", maxFloatUlp});
    r.measures.push_back({"max float ULP error on random pairs", maxTypicalUlp});
    r.measures.push_back({"max double ULP error vs long double", maxDoubleUlp});
    r.measures.push_back({"max float ULP error where the reference is below FLT_MIN", maxSubnormalUlp});
    Curve ulps{"float ULP error histogram", "upper bin edge (ulp; last = more)", "evaluations", {}, histogram, {}, {}};
    for (double e : edges) ulps.x.push_back(e);
    ulps.x.push_back(std::numeric_limits<double>::infinity());
    r.curves.push_back(ulps);
    {
        std::ostringstream where;
        where << "max float ULP error " << maxFloatUlp << " at wi=" << worstUlp.wi << " wo=" << worstUlp.wo << " ("
              << worstUlp.what << ")";
        r.notes.push_back(where.str());
    }
    decide(r);
    return r;
}

}  // namespace shadecheck
