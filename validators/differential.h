// Differential conformance: a candidate model (a user's plugin or C++ model) compared with a
// reference (a built-in model at mapped parameters, or a table) over a direction grid that
// reaches grazing angles and over the candidate's presets, which include both ends of every
// declared parameter range. It catches what no property validator can: a reciprocal,
// energy-conserving, consistently sampled BRDF that is the wrong function (a Fresnel exponent of
// 4, a roughness convention off by a square, a sign flipped in Oren-Nayar's B term).
//
// Compared: eval (per RGB channel) and pdf by relative error against a tolerance scaled by the
// condition at each point (validators/relative_error.h): the reference's, or the candidate's own
// where it is larger (its formula may be sensitive to the rounding of its inputs where the
// reference's is not: compareEval in differential.cpp), and the sample
// distribution by a two-sample chi-square test of the candidate's samples against the
// reference's. The result is one ValidationResult (validator "differential") with the maximum
// and RMS relative errors, where the worst one occurs (wi, wo, parameters of both models), and
// the reference parameters that took their default.
#pragma once

#include <algorithm>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "models/registry.h"
#include "validators/config.h"
#include "validators/parameter_map.h"
#include "validators/result.h"

namespace shadecheck {

// The default relative tolerance, per unit of condition: 64 float roundings (64·2^-24 ≈ 3.8e-6).
// Derivation: a float evaluation of a model's formula rounds each of its operations once, with
// relative error ≤ u = 2^-24; the longest dependency chain of the built-in formulas (Cook-Torrance:
// half vector, D, Smith Λ twice, exact Fresnel) is about 40 operations, so an error of ≤ 40u
// where the formula is well conditioned, and ≤ 40u·κ where its intermediates are amplified by the
// condition κ (relative_error.h) — the point is then allowed 64u·max(1, κ), 1.6 times that
// bound. Measured (differential_test.cpp): float instantiations of well-conditioned models
// (Lambert, Oren-Nayar, Lommel-Seeliger, Cook-Torrance GGX and Beckmann with Schlick Fresnel, at
// their typical presets) reach at most 0.09 of it; with the reference-rounding allowance below,
// every built-in model at every preset stays within it; the wrong-but-valid variants exceed it
// by orders of magnitude (their relative errors are 1e-2 and more).
inline constexpr double kDifferentialTolerance = 64.0 * unitRoundoff(DeclaredPrecision::Float32);

// The default tolerance for a candidate computing in `p`: the same 64 roundings, of p's unit
// roundoff, and never less than float32's (the compared directions are float values, and a
// double candidate may order its operations differently from the reference): 3.8e-6 for float64
// and float32, 64·2^-11 ≈ 0.031 for float16. Measured (cli/precision_cli_test.cpp): a correct
// half GGX (plugin/tests/ggx_plugin.c) is off by at most 0.014 relative, and its largest
// error/allowed ratio is 0.075; the faults the check exists for stay far outside even half's
// tolerance (α = r instead of r² there: relative error 61).
constexpr double differentialTolerance(DeclaredPrecision p) {
    return 64.0 * std::max(unitRoundoff(p), unitRoundoff(DeclaredPrecision::Float32));
}

// How much larger the reference formula's rounding is in the candidate's format than in float,
// where it is measured (DifferentialConfig::referenceRoundingFactor): to first order a formula's
// rounding error is proportional to u, so u_p / u_float32 for a narrower format, 1 otherwise.
constexpr double referenceRoundingScale(DeclaredPrecision p) {
    return std::max(1.0, unitRoundoff(p) / unitRoundoff(DeclaredPrecision::Float32));
}

// Family-wise significance of the sampling comparison over all incidences and parameter points,
// Šidák-corrected per test, as the sampling validator's.
inline constexpr double kDifferentialSignificance = 0.01;

struct DifferentialConfig {
    Tier tier = Tier::Quick;
    std::uint64_t seed = 0;
    // Per unit of condition; empty: differentialTolerance(the candidate's precision).
    std::optional<double> tolerance;
    // Also allowed: this many times the reference formula's own float rounding at each point
    // (|f_float − f_double| of the reference), when it has a float instantiation. It covers
    // rounding that the input condition does not see: cancellation inside the formula (exact
    // conductor Fresnel at n = 0.01, k = 100 loses 1e-4 in float near grazing) and rounding of
    // an intermediate at a stationary point (cos θh ≈ 1 raised to a power ke = 1e6 has a float
    // error of ke·u ≈ 0.06 where the input condition is 0). A float implementation of the same
    // formula in another order of operations rounds by the same order: 4 covers that.
    double referenceRoundingFactor = 4.0;
    bool comparePdf = true;
    bool compareSampling = true;
    double sampleScale = 1.0;
};

// What the candidate is compared with.
struct DifferentialReference {
    ModelEntry model;         // a table has no parameters; its `create` ignores its argument
    std::string description;  // "built-in model cook-torrance-ggx-...", "MERL table gold.binary"
    bool comparePdf = true;   // a table's pdf and sampling are not the material's
    bool compareSampling = true;
    // The absolute uncertainty of the reference's value at (wi, wo), added to the allowed error
    // (a table's interpolation error); empty for an exact reference.
    std::function<Rgb<double>(const Vec3<double>&, const Vec3<double>&)> uncertainty;
    // Pairs with cosθi or cosθo below this are not compared: a table does not resolve f nearer
    // the horizon than its last bin (0 for a model).
    double minimumCosine = 0.0;
};

// The reference as a built-in model.
DifferentialReference builtinReference(const ModelEntry& model);

// Compares the candidate at each of `presets` (its own presets) with the reference at the
// mapped parameters. Throws ParameterMapError for a bad map (before anything is evaluated) and
// for a mapped value outside the reference's range; a model that throws while evaluated gives an
// Error verdict. The reproduce command is left for the caller, which knows how it was invoked.
ValidationResult compareWithReference(const ModelEntry& candidate, const std::vector<const Preset*>& presets,
                                      const DifferentialReference& reference, const ParameterMap& map,
                                      const DifferentialConfig& config);

// The tolerance per unit of condition the comparison of a candidate in `candidate` uses.
double toleranceFor(const DifferentialConfig& config, DeclaredPrecision candidate);

// The (wi, wo) pairs compared for a candidate computing in `format`: validationPairs (grazing
// cosines down to 1e-7, azimuths, random and near-mirror pairs) rounded to float (to half for a
// float16 candidate), so the candidate and the double reference see the same inputs and only the
// formula's own rounding remains; without the pairs near wi = −wo whose half vector is not
// defined to float precision (directions.h, kMinHalfVectorLength), and without cosines below the
// square root of the format's smallest normal number (2^-7 in half, 2^-63 in float): below it
// the product cosθi·cosθo that every BRDF's denominator holds is subnormal, with fewer
// significant bits than the format has, and a correct formula in that format cannot resolve f.
std::vector<std::pair<Vec3<double>, Vec3<double>>> differentialPairs(Tier tier, std::uint64_t seed,
                                                                     DeclaredPrecision format);

}  // namespace shadecheck
