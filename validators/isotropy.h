// Isotropy: f unchanged when wi and wo rotate together about the normal, for models that claim
// it; a model that claims anisotropy (Ward) must be shown to change under such a rotation.
#pragma once

#include "models/model_handle.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck {

// A rotation by γ rounds each direction component by about an ulp (2^-52), which the lobe's
// condition number (at most 1/α² = 1e8 for roughness 1e-4, or the exponent 1e6) turns into at
// most ~2e-8 relative change in f. 1e-6 is well above that and far below real anisotropy
// (a 1% stretch of one axis changes f by ~1e-2).
// As for reciprocity, each evaluation is also allowed its own measured error against the
// model's long double instantiation (an approximate pow is isotropic only to its accuracy), and
// what rounding in the model's precision explains (roundingAllowance, relative_error.h).
inline constexpr double kIsotropyTolerance = 1e-6;

// Lobe tails below this fraction of the largest f are skipped (their relative error is underflow).
inline constexpr double kIsotropyFloor = 1e-12;

ValidationResult validateIsotropy(const ModelHandle& model, const ValidatorConfig& config);

}  // namespace shadecheck
