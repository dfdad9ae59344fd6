#include "validators/differential.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include "models/half.h"
#include "models/rng.h"
#include "validators/directions.h"
#include "validators/relative_error.h"
#include "validators/sample_block.h"
#include "validators/sphere_grid.h"
#include "validators/statistics.h"

namespace shadecheck {
namespace {

// w as the nearest direction a caller in `format` holds: float for float32 and float64 (the
// reference's float rounding is measured there), half for float16.
Vec3<double> roundedTo(DeclaredPrecision format, const Vec3<double>& w) {
    if (format == DeclaredPrecision::Float16) return vecCast<double>(vecCast<Half>(w));
    return vecCast<double>(vecCast<float>(w));
}

// Where a quantity was found, and how bad it was there.
struct Location {
    double relative = 0.0;  // relative error (floored)
    double ratio = 0.0;     // error / allowed error: > 1 fails
    Vec3<double> wi, wo;
    std::string candidateParameters, referenceParameters, what;
};

// The errors of one quantity (eval or pdf) over every pair and parameter point.
struct ErrorTally {
    std::string quantity;
    Location largestRelative, largestRatio;
    double sumSquares = 0.0;
    std::uint64_t count = 0;

    template <typename Describe>
    void offer(double relative, double ratio, const Location& where, Describe&& describe) {
        sumSquares += std::isfinite(relative) ? relative * relative : std::numeric_limits<double>::infinity();
        ++count;
        if (relative > largestRelative.relative || count == 1) {
            largestRelative = where;
            largestRelative.relative = relative;
            largestRelative.ratio = ratio;
            largestRelative.what = describe();
        }
        if (ratio > largestRatio.ratio || count == 1) {
            largestRatio = where;
            largestRatio.relative = relative;
            largestRatio.ratio = ratio;
            largestRatio.what = describe();
        }
    }
    double rms() const { return count ? std::sqrt(sumSquares / static_cast<double>(count)) : 0.0; }
};

struct Point {
    const ModelHandle& candidate;
    const ModelHandle& reference;
    std::string candidateParameters, referenceParameters;
};

std::string formatted(double v) {
    std::ostringstream s;
    s.precision(9);
    s << v;
    return s.str();
}

// The allowed absolute error: the tolerance per unit of condition, times the condition (at
// least 1), relative to the floored reference value, plus the reference's own uncertainty.
double allowedError(double tolerance, double condition, double reference, double floor, double uncertainty) {
    return tolerance * std::max(1.0, condition) * std::max(std::abs(reference), floor) + uncertainty;
}

double ratioOf(double candidate, double reference, double allowed) {
    if (!std::isfinite(candidate) || !std::isfinite(reference)) return std::numeric_limits<double>::infinity();
    double error = std::abs(candidate - reference);
    if (error == 0.0) return 0.0;
    return allowed > 0.0 ? error / allowed : std::numeric_limits<double>::infinity();
}

// The reference formula's own float rounding at (wi, wo): |f_float − f_double| per channel, 0
// when the reference has no float instantiation (a table).
Rgb<double> referenceFloatRounding(const ModelHandle& reference, const Vec3<double>& wi, const Vec3<double>& wo,
                                   const Rgb<double>& value) {
    if (!reference.hasPrecision(Precision::Float)) return Rgb<double>(0.0);
    Rgb<double> single = rgbCast<double>(reference.evalAt(Precision::Float, vecCast<long double>(wi), vecCast<long double>(wo)));
    Rgb<double> out;
    for (int c = 0; c < 3; ++c) {
        double d = std::abs(single[c] - value[c]);
        out[c] = std::isfinite(d) ? d : 0.0;
    }
    return out;
}

// What the candidate's format allows: the tolerance per unit of condition, how many of the
// reference's float roundings (scaled to the format), and the largest value the format holds. A
// reference value beyond that is compared as that value: the format cannot hold more, and
// careful code in it saturates there (models/scalar.h, saturateToFormat).
struct Allowance {
    double tolerance;
    double roundingFactor;
    double ceiling;

    static Allowance of(const DifferentialConfig& config, DeclaredPrecision format) {
        return {toleranceFor(config, format), config.referenceRoundingFactor * referenceRoundingScale(format),
                largestFinite(format)};
    }
    double held(double reference) const { return std::clamp(reference, -ceiling, ceiling); }
};

// The candidate's own condition at each pair, from its values at the six perturbed inputs (one
// batch): the change of its output over a rounding of its inputs in its own format (by 4u, which
// survives its rounding of them). It exceeds the reference's where the candidate's formula is
// sensitive off the unit sphere, which its rounded inputs are not on: dot(wi, normalize(wi + wo))
// is the cosine of the half angle exactly on the sphere and is conditioned like 1/|wi + wo| off
// it, where the reference's |wi + wo|/2 is not (measured: examples/glsl/ggx.glsl at α = 1, wi and
// wo 0.01 above the horizon facing each other, is 1.4e-5 off with the reference's condition 2 and
// its own 230).
double candidateStep(const Point& point) { return 4.0 * unitRoundoff(point.candidate.precision()); }

void compareEval(const Point& point, const std::vector<DirectionPair>& pairs, const DifferentialReference& reference,
                 const Allowance& allowance, ErrorTally& tally) {
    std::vector<Rgb<double>> values(pairs.size());
    const std::vector<Rgb<double>> candidates = point.candidate.evalBatch(pairs);
    const double step = candidateStep(point);
    const std::vector<Rgb<double>> perturbed = point.candidate.evalBatch(roundingPerturbations(pairs, step));
    double peak = 0.0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        values[k] = point.reference.eval(pairs[k].first, pairs[k].second);
        for (int c = 0; c < 3; ++c) values[k][c] = allowance.held(values[k][c]);
        for (int c = 0; c < 3; ++c) {
            if (std::isfinite(values[k][c])) peak = std::max(peak, std::abs(values[k][c]));
            if (std::isfinite(candidates[k][c])) peak = std::max(peak, std::abs(candidates[k][c]));
        }
    }
    const double floor = nearZeroFloor(peak);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const auto& [wi, wo] = pairs[k];
        const Rgb<double> want = values[k];
        const Rgb<double> got = candidates[k];
        const Rgb<double> referenceCondition = evalCondition(point.reference, wi, wo, want, floor);
        const Rgb<double> candidateCondition =
            evalConditionOf(std::span(perturbed).subspan(6 * k, 6), got, floor, step);
        const Rgb<double> uncertainty = reference.uncertainty ? reference.uncertainty(wi, wo) : Rgb<double>(0.0);
        const Rgb<double> rounding = referenceFloatRounding(point.reference, wi, wo, want);
        for (int c = 0; c < 3; ++c) {
            const double condition = std::max(referenceCondition[c], candidateCondition[c]);
            double allowed = allowedError(allowance.tolerance, condition, want[c], floor,
                                          uncertainty[c] + allowance.roundingFactor * rounding[c]);
            double relative = relativeError(got[c], want[c], floor);
            double ratio = ratioOf(got[c], want[c], allowed);
            tally.offer(relative, ratio, {0, 0, wi, wo, point.candidateParameters, point.referenceParameters, ""}, [&] {
                std::ostringstream s;
                s << "eval channel " << "rgb"[c] << ": candidate " << formatted(got[c]) << ", reference "
                  << formatted(want[c]) << ", relative error " << relative << ", allowed "
                  << allowed / std::max(std::abs(want[c]), floor) << " (condition " << referenceCondition[c]
                  << ", the candidate's " << candidateCondition[c] << ")";
                return s.str();
            });
        }
    }
}

void comparePdf(const Point& point, const std::vector<DirectionPair>& pairs, const Allowance& allowance,
                ErrorTally& tally) {
    std::vector<double> values(pairs.size());
    const std::vector<double> candidates = point.candidate.pdfBatch(pairs);
    const double step = candidateStep(point);
    const std::vector<double> perturbed = point.candidate.pdfBatch(roundingPerturbations(pairs, step));
    double peak = 0.0;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        values[k] = allowance.held(point.reference.pdf(pairs[k].first, pairs[k].second));
        if (std::isfinite(values[k])) peak = std::max(peak, std::abs(values[k]));
        if (std::isfinite(candidates[k])) peak = std::max(peak, std::abs(candidates[k]));
    }
    const double floor = nearZeroFloor(peak);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const auto& [wi, wo] = pairs[k];
        const double want = values[k], got = candidates[k];
        const double referenceCondition = pdfCondition(point.reference, wi, wo, want, floor);
        const double candidateCondition = pdfConditionOf(std::span(perturbed).subspan(6 * k, 6), got, floor, step);
        const double allowed =
            allowedError(allowance.tolerance, std::max(referenceCondition, candidateCondition), want, floor, 0.0);
        const double relative = relativeError(got, want, floor), ratio = ratioOf(got, want, allowed);
        tally.offer(relative, ratio, {0, 0, wi, wo, point.candidateParameters, point.referenceParameters, ""}, [&] {
            std::ostringstream s;
            s << "pdf: candidate " << formatted(got) << ", reference " << formatted(want) << ", relative error "
              << relative << ", allowed " << allowed / std::max(std::abs(want), floor) << " (condition "
              << referenceCondition << ", the candidate's " << candidateCondition << ")";
            return s.str();
        });
    }
}

// --- The sample distribution ------------------------------------------------------------------

// Counts of sampled wi on a (θ, φ) grid over the sphere, plus two categories: delta samples and
// draws that gave no (finite) sample.
std::vector<double> sampleHistogram(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                                    std::uint64_t samples, int thetaBins) {
    const SphereGrid grid{thetaBins, 2 * thetaBins};
    std::vector<double> counts(static_cast<std::size_t>(grid.cells()) + 2, 0.0);
    // The samples in one batch (a shader draws them in one dispatch), as drawn one by one.
    for (const std::optional<BrdfSample<double>>& s : drawSampleBlock(model, wo, seed, 0, samples)) {
        bool finite = s && std::isfinite(s->wi.x) && std::isfinite(s->wi.y) && std::isfinite(s->wi.z);
        if (!finite) {
            counts.back() += 1.0;
            continue;
        }
        if (s->isDelta()) {
            counts[counts.size() - 2] += 1.0;
            continue;
        }
        counts[static_cast<std::size_t>(grid.cellOf(s->wi))] += 1.0;
    }
    return counts;
}

// Two-sample chi-square for equal sample sizes (Press et al., Numerical Recipes 3rd ed. §14.3.2,
// eq. 14.3.3 with R = S): Σ (Rᵢ − Sᵢ)²/(Rᵢ + Sᵢ), cells with fewer than 2·kMinExpectedCount
// samples in the two together (an expectation below kMinExpectedCount in each) pooled into one
// (Cochran's rule on the pooled expectation), dof = cells − 1.
ChiSquareResult twoSampleChiSquare(const std::vector<double>& a, const std::vector<double>& b) {
    ChiSquareResult result;
    double pooledA = 0.0, pooledB = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        double total = a[k] + b[k];
        if (total == 0.0) continue;
        if (total < 2.0 * kMinExpectedCount) {
            pooledA += a[k];
            pooledB += b[k];
            ++result.cellsPooled;
            continue;
        }
        result.statistic += (a[k] - b[k]) * (a[k] - b[k]) / total;
        ++result.cellsUsed;
    }
    if (pooledA + pooledB > 0.0) {
        result.statistic += (pooledA - pooledB) * (pooledA - pooledB) / (pooledA + pooledB);
        ++result.cellsUsed;
    }
    result.dof = result.cellsUsed - 1;
    result.pValue = result.dof >= 1 ? chiSquareSurvival(result.statistic, result.dof) : 1.0;
    return result;
}

std::vector<Vec3<double>> samplingIncidences(Tier tier) {
    // A grazing incidence is always included (cosθo = 0.01), as in the sampling validator.
    std::vector<Vec3<double>> wos = {directionAtDegrees(37.0, 20.0), directionFromCosine(0.01, 1.1)};
    if (tier == Tier::Full) {
        wos.push_back(directionAtDegrees(0.0, 0.0));
        wos.push_back(directionAtDegrees(65.0, 200.0));
    }
    for (auto& w : wos) w = roundedTo(DeclaredPrecision::Float32, w);
    return wos;
}

struct SamplingOutcome {
    double minP = 1.0;
    int tests = 0;
    std::uint64_t samples = 0;
    Vec3<double> wo;
    std::string candidateParameters, referenceParameters, what;
};

SamplingOutcome compareSampling(const std::vector<Point>& points, Tier tier, std::uint64_t seed, double scale) {
    SamplingOutcome out;
    const std::vector<Vec3<double>> wos = samplingIncidences(tier);
    // About 50 samples per hemisphere cell of a diffuse lobe at 2e4 on 20×40.
    constexpr PerTier<int> kThetaBins{20, 40};
    constexpr PerTier<double> kSamples{2e4, 1e5};
    const int thetaBins = kThetaBins(tier);
    const auto samples = static_cast<std::uint64_t>(kSamples(tier) * scale);
    for (std::size_t p = 0; p < points.size(); ++p) {
        for (std::size_t k = 0; k < wos.size(); ++k) {
            std::uint64_t caseSeed = hashCombine(hashCombine(seed, p), k);
            // Independent streams for the two models: a two-sample test needs independent samples.
            auto a = sampleHistogram(points[p].candidate, wos[k], hashCombine(caseSeed, 1), samples, thetaBins);
            auto b = sampleHistogram(points[p].reference, wos[k], hashCombine(caseSeed, 2), samples, thetaBins);
            ChiSquareResult chi = twoSampleChiSquare(a, b);
            out.samples += 2 * samples;
            ++out.tests;
            if (chi.pValue < out.minP || out.tests == 1) {
                out.minP = chi.pValue;
                out.wo = wos[k];
                out.candidateParameters = points[p].candidateParameters;
                out.referenceParameters = points[p].referenceParameters;
                std::ostringstream s;
                s << "sampling: two-sample chi-square " << chi.statistic << " on " << chi.dof << " dof, p = "
                  << chi.pValue << " (" << samples << " samples from each model)";
                out.what = s.str();
            }
        }
    }
    return out;
}

void addTallyMeasures(ValidationResult& r, const ErrorTally& t) {
    r.measures.push_back({t.quantity + " max relative error", t.largestRelative.relative});
    r.measures.push_back({t.quantity + " RMS relative error", t.rms()});
    r.measures.push_back({t.quantity + " worst error / allowed", t.largestRatio.ratio});
    std::ostringstream s;
    s << t.quantity << ": max relative error " << t.largestRelative.relative << ", RMS " << t.rms() << " over "
      << t.count << " values; the max at wi=" << t.largestRelative.wi << " wo=" << t.largestRelative.wo
      << ", candidate " << t.largestRelative.candidateParameters << ", reference "
      << t.largestRelative.referenceParameters << ": " << t.largestRelative.what;
    r.notes.push_back(s.str());
}

}  // namespace

DifferentialReference builtinReference(const ModelEntry& model) {
    DifferentialReference reference;
    reference.model = model;
    reference.description = "built-in model " + model.info.name;
    return reference;
}

double toleranceFor(const DifferentialConfig& config, DeclaredPrecision candidate) {
    return config.tolerance.value_or(differentialTolerance(candidate));
}

std::vector<DirectionPair> differentialPairs(Tier tier, std::uint64_t seed, DeclaredPrecision format) {
    std::vector<DirectionPair> pairs;
    constexpr PerTier<int> kRandomPairs{64, 512};
    const double resolvedCosine = std::sqrt(smallestNormal(format));
    for (const auto& [wi, wo] : validationPairs(seed, kRandomPairs(tier), false)) {
        DirectionPair p{roundedTo(format, wi), roundedTo(format, wo)};
        if (wellConditioned(p) && std::min(p.first.z, p.second.z) >= resolvedCosine) pairs.push_back(p);
    }
    return pairs;
}

ValidationResult compareWithReference(const ModelEntry& candidate, const std::vector<const Preset*>& presets,
                                      const DifferentialReference& reference, const ParameterMap& map,
                                      const DifferentialConfig& config) {
    ValidationResult r;
    r.validator = "differential";
    r.model = candidate.info.name;
    r.preset = presets.size() == 1 ? presets.front()->name : "sweep";
    r.claimed = true;
    r.seed = config.seed;
    r.tier = toString(config.tier);
    r.figureName = "max relative error";
    r.precision = toString(candidate.precision);
    const Allowance allowance = Allowance::of(config, candidate.precision);
    const double tolerance = allowance.tolerance;
    r.threshold = tolerance;
    // A sampler known by its samples only (a BRDF Explorer isFunc) has no pdf(wi, wo) to compare;
    // its distribution is compared by the sampling test.
    const bool candidateHasPdf = candidate.info.samplerDensity == SamplerDensity::Function;
    const bool withPdf = config.comparePdf && reference.comparePdf && candidateHasPdf;
    const bool withSampling = config.compareSampling && reference.compareSampling;

    // Every mapped setting first: a bad map is bad input, reported before anything is evaluated.
    map.resolve(reference.model.schema, candidate.schema);
    std::vector<ParameterSet> referenceValues;
    for (const Preset* p : presets) referenceValues.push_back(map.apply(reference.model.schema, candidate.schema, p->values));

    r.notes.push_back("reference: " + reference.description);
    if (!reference.model.schema.empty())
        r.notes.push_back("parameter map" + (map.text().empty() ? std::string(" (none given)") : " '" + map.text() + "'") +
                          ": " + map.describe(reference.model.schema, candidate.schema));
    {
        std::ostringstream s;
        s << "compared: eval" << (withPdf ? ", pdf" : "") << (withSampling ? ", sample distribution" : "")
          << " at " << presets.size() << " parameter settings of the candidate";
        if (!candidateHasPdf && config.comparePdf) s << " (pdf not compared: the candidate's sampler reports its density only at its samples)";
        r.notes.push_back(s.str());
    }

    std::vector<DirectionPair> pairs;
    for (const auto& p : differentialPairs(config.tier, config.seed, candidate.precision))
        if (std::min(p.first.z, p.second.z) >= reference.minimumCosine) pairs.push_back(p);
    ErrorTally eval{"eval", {}, {}, 0.0, 0}, pdf{"pdf", {}, {}, 0.0, 0};
    SamplingOutcome sampling;
    std::vector<ModelHandle> candidates, references;
    try {
        for (std::size_t k = 0; k < presets.size(); ++k) {
            candidates.push_back(candidate.create(presets[k]->values));
            references.push_back(reference.model.create(referenceValues[k]));
        }
        std::vector<Point> points;
        for (std::size_t k = 0; k < presets.size(); ++k)
            points.push_back({candidates[k], references[k], presets[k]->name + ": " + presets[k]->values.toString(),
                              reference.model.schema.empty() ? reference.model.info.name : referenceValues[k].toString()});
        for (const Point& point : points) {
            compareEval(point, pairs, reference, allowance, eval);
            if (withPdf) comparePdf(point, pairs, allowance, pdf);
        }
        if (withSampling) {
            sampling = compareSampling(points, config.tier, config.seed, config.sampleScale);
            const double alpha = sidakLevel(kDifferentialSignificance, sampling.tests);
            const bool deterministicOk = eval.largestRatio.ratio <= 1.0 && (!withPdf || pdf.largestRatio.ratio <= 1.0);
            if (sampling.minP < alpha && deterministicOk) {
                // The re-run rule of the suite: ten times the samples and a fresh seed decide.
                std::uint64_t again = hashCombine(config.seed, hashString("re-run"));
                SamplingOutcome second = compareSampling(points, config.tier, again, 10.0 * config.sampleScale);
                r.runs = {{config.seed, sampling.samples, sampling.minP, false, "sampling p = " + formatted(sampling.minP)},
                          {again, second.samples, second.minP, second.minP >= alpha,
                           "sampling p = " + formatted(second.minP)}};
                r.notes.push_back("first sampling run failed (p = " + formatted(sampling.minP) + " < " + formatted(alpha) +
                                  "); re-run with 10x samples and seed " + std::to_string(again) + " decides");
                second.samples += sampling.samples;
                sampling = second;
            }
        }
    } catch (const ParameterMapError&) {
        throw;
    } catch (const std::exception& e) {
        r.verdict = Verdict::Error;
        r.message = std::string("evaluating the models failed: ") + e.what();
        return r;
    }

    const double alpha = withSampling ? sidakLevel(kDifferentialSignificance, sampling.tests) : 0.0;
    const bool evalOk = eval.largestRatio.ratio <= 1.0;
    const bool pdfOk = !withPdf || pdf.largestRatio.ratio <= 1.0;
    const bool samplingOk = !withSampling || sampling.minP >= alpha;
    r.holds = evalOk && pdfOk && samplingOk;
    r.statisticalFailure = evalOk && pdfOk && !samplingOk;
    r.samples = sampling.samples;
    r.figure = std::max(eval.largestRelative.relative, withPdf ? pdf.largestRelative.relative : 0.0);
    {
        std::ostringstream t;
        t << "<= " << tolerance << " x max(1, condition) per value (" << toString(candidate.precision) << ")";
        if (withSampling) t << "; sampling p >= " << alpha;
        r.thresholdText = t.str();
    }

    // The worst case: where the verdict is decided (the largest error/allowed ratio, or the
    // lowest sampling p-value when eval and pdf agree).
    const ErrorTally* decisive = (withPdf && pdf.largestRatio.ratio > eval.largestRatio.ratio) ? &pdf : &eval;
    const Location& worst = decisive->largestRatio;
    if (!evalOk || !pdfOk || samplingOk) {
        r.worst = {worst.wi, worst.wo, worst.candidateParameters, worst.what + "; reference parameters " + worst.referenceParameters};
    } else {
        r.worst = {Vec3<double>{0.0, 0.0, 0.0}, sampling.wo, sampling.candidateParameters,
                   sampling.what + "; reference parameters " + sampling.referenceParameters};
    }
    addTallyMeasures(r, eval);
    if (withPdf) addTallyMeasures(r, pdf);
    if (withSampling) {
        r.measures.push_back({"sampling min p-value", sampling.minP});
        r.notes.push_back(sampling.what + " at wo=" + [&] {
            std::ostringstream s;
            s << sampling.wo;
            return s.str();
        }() + ", candidate " + sampling.candidateParameters);
    }
    r.measures.push_back({"direction pairs", static_cast<double>(pairs.size())});
    r.measures.push_back({"parameter settings", static_cast<double>(presets.size())});
    decide(r);
    return r;
}

}  // namespace shadecheck
