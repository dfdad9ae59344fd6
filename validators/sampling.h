// Sampling consistency: `sample` must draw directions from the density `pdf` describes, and its
// record must agree with eval and pdf.
//
// - chi-square goodness of fit of sampled wi against pdf on a (θ, φ) grid over the whole sphere
//   (80×160, 1e6 samples on each model's typical preset, as pbrt-v4), expected counts by
//   integrating pdf over each cell, low counts pooled, Šidák-corrected over the incidences;
// - the pdf integrating to the fraction of samples that are not delta (1 for most models);
// - for every sample: its pdf equal to pdf(wi, wo), its f equal to eval(wi, wo), and its weight
//   equal to eval·cosθi/pdf (the check whose absence mitsuba3#134 reports);
// - delta samples checked exactly: the mirror direction, weight = f·cosθi/pdf, finite values.
// A grazing incidence (cosθo = 0.01) is always among the incidences.
#pragma once

#include "models/model_handle.h"
#include "validators/config.h"
#include "validators/result.h"
#include "validators/statistics.h"

namespace shadecheck {

// Family-wise significance over the incidences of one (model, preset): pbrt-v4's and Mitsuba's
// 0.01, Šidák-corrected per incidence.
inline constexpr double kSamplingSignificance = 0.01;

// The sample record and eval/pdf compute the same formulas along different paths in double;
// their rounding differs by a few ulps amplified by the lobe's condition number (≤ 1e8, see
// kReciprocityTolerance): ≤ 1e-7 relative. Real bugs (a missing cosθ, swapped arguments) are
// O(1e-2) or more.
inline constexpr double kConsistencyTolerance = 1e-6;

// The sampled delta direction must be the mirror of wo to within kDeltaDirectionRoundings·u of the
// model's precision: the model holds wo rounded to its precision (each component within u), and
// mirrors it exactly (sign flips) or by 2(w·n)n − w (a few roundings more), so the distance from
// the mirror of the double wo is within about 4u. 64u leaves room; a wrong mirror (the half
// vector, a flipped x) is off by 1e-2 or more. Measured: 0.54u in float32 (mirror, sign flips).
inline constexpr double kDeltaDirectionRoundings = 64.0;

// Quadrature error allowed in ∫pdf on top of the binomial bound on the sampled fraction: the
// cells are integrated with Gauss-Legendre at a quarter of the lobe width, accurate to 1e-5
// for smooth lobes; 1e-3 also covers lobes at the resolution limit.
inline constexpr double kPdfIntegralTolerance = 1e-3;

ValidationResult validateSampling(const ModelHandle& model, const ValidatorConfig& config);

// The chi-square p-value of one incidence alone (used by the false-alarm measurement):
// `samples` draws from stream `seed` at wo, on a thetaBins × 2·thetaBins grid.
double samplingPValue(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                      std::uint64_t samples, int thetaBins);

}  // namespace shadecheck
