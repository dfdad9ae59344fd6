// Energy conservation: the directional albedo ρ(wo) ≤ 1 over a sweep of θo from the normal to
// 89.9° (and several azimuths for anisotropic models), by Monte Carlo with a confidence bound.
// Fails only when the bound says ρ exceeds 1 + tolerance; the record carries the albedo curve.
#pragma once

#include "models/model_handle.h"
#include "validators/config.h"
#include "validators/furnace.h"
#include "validators/result.h"

namespace shadecheck {

// Family-wise significance of the whole sweep (all angles and channels), Šidák-corrected per
// angle: a correct model at albedo exactly 1 is flagged with probability at most 1%.
inline constexpr double kEnergySignificance = 0.01;

// Albedo above 1 by less than this is not called a gain: it is well below any normalization
// error worth reporting (0.1%). On top of it comes the rounding of the weights in the model's
// precision, as for the furnace (furnace.h: kFurnaceRoundings·u, 3.9e-3 in binary16, where a
// normalization constant alone may round up by u).
inline constexpr double kEnergyTolerance = 1e-3;

// The largest albedo bound that holds for a model computing in precision p.
inline double energyThreshold(DeclaredPrecision p) { return 1.0 + kEnergyTolerance + furnaceRoundingSlack(p, 0); }

ValidationResult validateEnergy(const ModelHandle& model, const ValidatorConfig& config);

}  // namespace shadecheck
