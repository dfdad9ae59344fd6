// How far a candidate value is from a reference value, and how far it may be: the relative
// error with a floor for near-zero values, and the condition of a model's eval and pdf under
// float-sized rounding of its inputs, which scales the tolerance of a differential comparison.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "models/model_handle.h"
#include "models/parameters.h"
#include "validators/evaluation_error.h"

namespace shadecheck {

// The unit roundoff of float: a correctly rounded float operation has relative error ≤ 2^-24.
inline constexpr double kFloatUnitRoundoff = unitRoundoff(DeclaredPrecision::Float32);

// A value below a millionth of the largest reference value over the compared directions (of
// one parameter setting) is "near zero": its error is measured against that floor instead of its
// own size. It is a millionth of the brightest response of the lobe, below what an 8-bit, or even
// a 16-bit half-float, pixel resolves, so a difference there changes no rendered image, while
// relative error at an exact zero of the reference (a lobe's edge) is meaningless.
inline constexpr double kNearZeroFraction = 1e-6;

inline double nearZeroFloor(double peak) {
    return std::max(kNearZeroFraction * peak, std::numeric_limits<double>::min());
}

// |candidate − reference| / max(|reference|, floor); infinite when the candidate is not finite.
inline double relativeError(double candidate, double reference, double floor) {
    if (!std::isfinite(candidate) || !std::isfinite(reference)) return std::numeric_limits<double>::infinity();
    return std::abs(candidate - reference) / std::max(std::abs(reference), floor);
}

// The six input components of (wi, wo), each scaled by (1 + step): by default one float rounding
// of each.
template <typename F>
void forEachRoundingPerturbation(const Vec3<double>& wi, const Vec3<double>& wo, F&& visit,
                                 double step = kFloatUnitRoundoff) {
    for (int k = 0; k < 6; ++k) {
        Vec3<double> a = wi, b = wo;
        double& component = k < 3 ? (k == 0 ? a.x : (k == 1 ? a.y : a.z)) : (k == 3 ? b.x : (k == 4 ? b.y : b.z));
        component *= 1.0 + step;
        visit(a, b);
    }
}

// The condition of eval at (wi, wo), channel by channel: Σ_k |f(x ⊕ δ_k) − f(x)| / (u·max(|f|, floor))
// over the six input components x_k perturbed by one float rounding δ_k = u·x_k (u = 2^-24), in
// double. It is the relative change of f per relative change of its inputs, in units of u: 1 to
// 10 for smooth lobes, about ke for a cosine power, 2/α near the peak of a microfacet lobe, and
// large at a discontinuity. A float evaluation rounds the directional intermediates (h, cosθh,
// wi·wo, ...) by about u each, and f inherits each such rounding amplified by this condition:
// that is the factor by which a float candidate's error exceeds a few ulps.
// `step` is the relative perturbation (float's u by default).
inline Rgb<double> evalConditionOf(std::span<const Rgb<double>> perturbed, const Rgb<double>& value, double floor,
                                   double step = kFloatUnitRoundoff) {
    Rgb<double> condition(0.0);
    for (const Rgb<double>& f : perturbed)
        for (int c = 0; c < 3; ++c) {
            double change = std::abs(f[c] - value[c]);
            condition[c] += std::isfinite(change) ? change / (step * std::max(std::abs(value[c]), floor)) : 0.0;
        }
    return condition;
}

// The six perturbed inputs of each pair, six after six: evalConditionOf and pdfConditionOf take
// the model's values at six of them, in this order, so that a caller evaluates all in one batch.
inline std::vector<std::pair<Vec3<double>, Vec3<double>>> roundingPerturbations(
    std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs, double step = kFloatUnitRoundoff) {
    std::vector<std::pair<Vec3<double>, Vec3<double>>> perturbed;
    perturbed.reserve(6 * pairs.size());
    for (const auto& [wi, wo] : pairs)
        forEachRoundingPerturbation(
            wi, wo, [&](const Vec3<double>& a, const Vec3<double>& b) { perturbed.emplace_back(a, b); }, step);
    return perturbed;
}

inline Rgb<double> evalCondition(const ModelHandle& model, const Vec3<double>& wi, const Vec3<double>& wo,
                                 const Rgb<double>& value, double floor, double step = kFloatUnitRoundoff) {
    const std::pair<Vec3<double>, Vec3<double>> pair{wi, wo};
    return evalConditionOf(model.evalBatch(roundingPerturbations({&pair, 1}, step)), value, floor, step);
}

// How far apart two evaluations of f, at (wi1, wo1) and at (wi2, wo2), may be relative to the
// larger, channel by channel, through rounding alone when the model computes in precision p (a
// symmetry broken by less is not broken). Each evaluation rounds its six inputs, which f turns
// into about κ·u (κ the condition above, measured here by perturbing each input by 4u, so that
// the perturbation survives the model's own rounding of its inputs), and its own operations a few
// u more: c·u·(2 + κ₁ + κ₂) in all. The multiple c is measured, not bounded: a worst-case bound
// (40 operations on the longest chain, 40u) is far above what rounding does and, in binary16
// (u = 4.9e-4), above a 2 % asymmetry. On the correct float plugins (plugin/tests/float_plugin.c,
// ggx_plugin.c: Lambert, normalized Phong up to n = 500, Oren-Nayar, GGX), reciprocity and
// isotropy pass for every preset from c = 4 (at c = 1, Phong n = 500 exceeds it by 3e-5);
// kSymmetryRoundings = 16 is four times that. In float64 the allowance stays below the fixed
// symmetry tolerances (1e-6) wherever κ₁ + κ₂ < 5.6e8; in float32 it is 9.5e-7·(2 + κ₁ + κ₂);
// in binary16 0.78 %·(2 + κ₁ + κ₂), so a 2 % asymmetry is told from rounding where κ₁ + κ₂ < 0.56
// (a flat lobe) and is within half precision's reach of rounding elsewhere.
inline constexpr double kSymmetryRoundings = 16.0;

// What a symmetry verdict's threshold text adds: the allowance, and the precision it is taken at.
inline std::string roundingAllowanceText(DeclaredPrecision p) {
    return " beyond rounding, " + shortestNumber(kSymmetryRoundings) + "u(2 + k1 + k2) with u of " + toString(p);
}

inline Rgb<double> roundingAllowance(const ModelHandle& model, const Vec3<double>& wi1, const Vec3<double>& wo1,
                                     const Rgb<double>& f1, const Vec3<double>& wi2, const Vec3<double>& wo2,
                                     const Rgb<double>& f2) {
    const double u = unitRoundoff(model.precision());
    const double floor = std::numeric_limits<double>::min();
    const Rgb<double> kappa1 = evalCondition(model, wi1, wo1, f1, floor, 4.0 * u);
    const Rgb<double> kappa2 = evalCondition(model, wi2, wo2, f2, floor, 4.0 * u);
    Rgb<double> allowance;
    for (int c = 0; c < 3; ++c) allowance[c] = kSymmetryRoundings * u * (2.0 + kappa1[c] + kappa2[c]);
    return allowance;
}

// The relative difference of two evaluations of f that a symmetry check (reciprocity, isotropy)
// holds against the model, channel by channel: what is left after the model's own error against
// its long double instantiation (evaluation_error.h) and what rounding in its precision explains.
// Both allowances cost extra evaluations, so each is computed only when a channel's difference
// exceeds the tolerance, and once per pair of evaluations.
class SymmetryExcess {
public:
    SymmetryExcess(const ModelHandle& model, const Vec3<double>& wi1, const Vec3<double>& wo1, const Rgb<double>& f1,
                   const Vec3<double>& wi2, const Vec3<double>& wo2, const Rgb<double>& f2)
        : model_(model), wi1_(wi1), wo1_(wo1), wi2_(wi2), wo2_(wo2), f1_(f1), f2_(f2) {}

    double of(double difference, int channel, double tolerance) {
        if (!(difference > tolerance) || !std::isfinite(difference)) return difference;
        if (!modelError_)
            modelError_ = evaluationError(model_, wi1_, wo1_, f1_) + evaluationError(model_, wi2_, wo2_, f2_);
        const double excess = std::max(0.0, difference - (*modelError_)[channel]);
        if (!(excess > tolerance)) return excess;
        if (!rounding_) rounding_ = roundingAllowance(model_, wi1_, wo1_, f1_, wi2_, wo2_, f2_);
        return std::max(0.0, excess - (*rounding_)[channel]);
    }

private:
    const ModelHandle& model_;
    Vec3<double> wi1_, wo1_, wi2_, wo2_;
    Rgb<double> f1_, f2_;
    std::optional<Rgb<double>> modelError_, rounding_;
};

// The same for pdf.
inline double pdfConditionOf(std::span<const double> perturbed, double value, double floor,
                             double step = kFloatUnitRoundoff) {
    double condition = 0.0;
    for (double p : perturbed) {
        double change = std::abs(p - value);
        condition += std::isfinite(change) ? change / (step * std::max(std::abs(value), floor)) : 0.0;
    }
    return condition;
}

inline double pdfCondition(const ModelHandle& model, const Vec3<double>& wi, const Vec3<double>& wo, double value,
                           double floor, double step = kFloatUnitRoundoff) {
    const std::pair<Vec3<double>, Vec3<double>> pair{wi, wo};
    return pdfConditionOf(model.pdfBatch(roundingPerturbations({&pair, 1}, step)), value, floor, step);
}

}  // namespace shadecheck
