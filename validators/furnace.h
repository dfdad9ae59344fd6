// White furnace: a configuration that claims to lose no energy (a "lossless" preset: Lambert
// kd = 1, mirror ρs = 1, microfacet with F = 1 and multiple-scattering compensation) must give
// ρ(wo) = 1 at every θo within the statistical bound. Every other configuration reports the
// energy it loses per angle (the Kulla-Conty loss curve for a microfacet model).
#pragma once

#include "models/model_handle.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck {

// Family-wise level of the two-sided test |ρ − 1| ≤ bound over all angles and channels.
inline constexpr double kFurnaceSignificance = 0.01;

// Rounding slack for estimators of zero variance (Lambert kd = 1 under cosine sampling, where the
// confidence bound is 0): each weight f·cosθi/pdf is 1 to within the model's own roundings, about
// 4 (f, pdf, the product and the quotient) plus the rounding of its input cosθ, so within
// kFurnaceRoundings·u of the model's precision (models/precision.h); the validator sums n weights
// in double, adding at most n·2^-53. Measured: 0.4u in float32 (Lambert white, 2.3e-8).
inline constexpr double kFurnaceRoundings = 8.0;

// The slack for `samples` weights of a model computing in precision p.
inline double furnaceRoundingSlack(DeclaredPrecision p, std::uint64_t samples) {
    return kFurnaceRoundings * unitRoundoff(p) + static_cast<double>(samples) * unitRoundoff(DeclaredPrecision::Float64);
}

ValidationResult validateFurnace(const ModelHandle& model, const ValidatorConfig& config);

}  // namespace shadecheck
