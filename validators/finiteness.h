// Non-negativity and finiteness of f, pdf and the sample record (wi, f, pdf, weight) over the
// whole domain: directions from exact normal incidence to exact grazing (cosθ = 0), directions
// below the horizon, and random numbers at the ends of [0, 1) where warps reach the horizon.
#pragma once

#include "models/model_handle.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck {

// A sampled wi must be a unit vector to within kUnitLengthRoundings·u, u the unit roundoff of
// the model's precision (models/precision.h). Derivation: a warp computes each component from its
// random numbers with a few correctly rounded operations (a sqrt, a cos or sin, a product: each
// component within about 4u relative); a reflection about a sampled half vector adds a dot
// product and a multiply-subtract (about 6u more). |wi|² sums three squares (2u each and 2u for
// the sum), so | |wi| − 1 | stays within about 16u; 64u is four times that. Measured on every
// built-in sampler (finiteness measure "unit-length error", quick tier): at most 9.0u in float64
// and 9.8u in float32 (Cook-Torrance dielectric, a refracted-then-reflected half vector). An
// unnormalised direction (a missing normalize, a half vector used as wi) is off by
// 1e-2 or more, above 64u in every precision: 64·2⁻¹¹ = 0.031 in float16, 3.8e-6 in float32,
// 7.1e-15 in float64.
inline constexpr double kUnitLengthRoundings = 64.0;

ValidationResult validateFiniteness(const ModelHandle& model, const ValidatorConfig& config);

}  // namespace shadecheck
