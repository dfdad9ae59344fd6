// How far a candidate value is from a reference value, and how far it may be: the relative
// error with a floor for near-zero values, and the condition of a model's eval and pdf under
// float-sized rounding of its inputs, which scales the tolerance of a differential comparison.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "models/model_handle.h"

namespace shadecheck {

// The unit roundoff of float: a correctly rounded float operation has relative error ≤ 2^-24.
inline constexpr double kFloatUnitRoundoff = 0x1p-24;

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

// The six input components of (wi, wo), each scaled by (1 + 2^-24): one float rounding of each.
template <typename F>
void forEachRoundingPerturbation(const Vec3<double>& wi, const Vec3<double>& wo, F&& visit) {
    for (int k = 0; k < 6; ++k) {
        Vec3<double> a = wi, b = wo;
        double& component = k < 3 ? (k == 0 ? a.x : (k == 1 ? a.y : a.z)) : (k == 3 ? b.x : (k == 4 ? b.y : b.z));
        component *= 1.0 + kFloatUnitRoundoff;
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
inline Rgb<double> evalCondition(const ModelHandle& model, const Vec3<double>& wi, const Vec3<double>& wo,
                                 const Rgb<double>& value, double floor) {
    Rgb<double> condition(0.0);
    forEachRoundingPerturbation(wi, wo, [&](const Vec3<double>& a, const Vec3<double>& b) {
        Rgb<double> perturbed = model.eval(a, b);
        for (int c = 0; c < 3; ++c) {
            double change = std::abs(perturbed[c] - value[c]);
            condition[c] += std::isfinite(change) ? change / (kFloatUnitRoundoff * std::max(std::abs(value[c]), floor))
                                                  : 0.0;
        }
    });
    return condition;
}

// The same for pdf.
inline double pdfCondition(const ModelHandle& model, const Vec3<double>& wi, const Vec3<double>& wo, double value,
                           double floor) {
    double condition = 0.0;
    forEachRoundingPerturbation(wi, wo, [&](const Vec3<double>& a, const Vec3<double>& b) {
        double change = std::abs(model.pdf(a, b) - value);
        condition += std::isfinite(change) ? change / (kFloatUnitRoundoff * std::max(std::abs(value), floor)) : 0.0;
    });
    return condition;
}

}  // namespace shadecheck
