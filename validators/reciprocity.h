// Helmholtz reciprocity: f(wi, wo) = f(wo, wi) within a relative tolerance, on a stratified
// grid of pairs (grazing down to cosθ = 1e-7, exact normal incidence) plus random and
// near-mirror pairs. Reports the worst pair, its relative error and its ratio.
#pragma once

#include "models/model_handle.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck {

// Two evaluations of one symmetric formula with the arguments swapped round differently: a few
// ulps in each direction component (2^-52 ≈ 2.2e-16 each), amplified by the lobe's condition
// number, at most the largest exponent the models declare (1e6, Phong) or 1/α² for roughness
// α ≥ 1e-4 (1e8): below 1e-7 relative. 1e-6 is ten times that, and four orders of magnitude
// below the smallest real asymmetry we look for (a Fresnel term at the wrong angle, 1e-2).
//
// A model whose double evaluation is itself an approximation (a polynomial pow, a fitted table)
// is allowed, on top, its own measured error against its long double instantiation at each of
// the two evaluations: a symmetry is broken only by more than the model's evaluation error.
// A model computing in less than double (float32, float16: declared, or the float instantiation
// of a built-in) is allowed, on top, what its rounding explains at that pair:
// roundingAllowance (validators/relative_error.h), 64u·(2 + κ₁ + κ₂) with u its unit roundoff
// and κ the condition of f at each evaluation.
inline constexpr double kReciprocityTolerance = 1e-6;

// Values below this fraction of the largest f seen are lobe tails: there the relative error
// measures only underflow, so they are skipped.
inline constexpr double kReciprocityFloor = 1e-12;

ValidationResult validateReciprocity(const ModelHandle& model, const ValidatorConfig& config);

}  // namespace shadecheck
