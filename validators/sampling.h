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
//
// A sampler known by its samples only (SamplerDensity::AtSamplesOnly: a BRDF Explorer isFunc,
// which reports each direction's density but has no pdf(wi, wo)) cannot be tested against its
// pdf. It is judged by what a renderer does with it: the estimate of each cell's reflectance from
// the samples, (1/N) Σ 1_cell(wi)·f cosθi/pdf (the weights' mean over channels), must agree with
// the cell's quadrature ∫cell f cosθi dω (an unbiased estimator, whatever density the sampler
// draws from, if and only if the density it reports is the density it draws and it reaches every
// direction where f cosθi > 0). Per incidence: every upper-hemisphere cell with at least
// kMinSamplesPerRegion samples, the other cells pooled, and the whole hemisphere (which also sees
// directions the sampler never reaches) are each a two-sided z-test, the standard deviation
// estimated from the weights' own spread (plus the quadrature's uncertainty and the records'
// rounding), Šidák-corrected over the tests and then over the incidences. Each record's f and
// weight are checked against eval as for any sampler.
#pragma once

#include "models/model_handle.h"
#include "validators/config.h"
#include "validators/result.h"
#include "validators/sphere_grid.h"
#include "validators/statistics.h"

namespace shadecheck {

// Family-wise significance over the incidences of one (model, preset): pbrt-v4's and Mitsuba's
// 0.01, Šidák-corrected per incidence.
inline constexpr double kSamplingSignificance = 0.01;

// The sample record and eval/pdf compute the same formulas along different paths; their
// rounding differs by a few ulps amplified by the lobe's condition number (≤ 1e8, see
// kReciprocityTolerance): ≤ 1e-7 relative in double. In a narrower precision the weight
// f·cosθi/pdf is rounded by the model (two operations, ≤ 2u) and recomputed here in double, and a
// record formed by another path than eval and pdf differs by its own few roundings:
// kConsistencyRoundings·u covers both with a factor 8 to spare. Below float64 the path also
// rounds the direction-dependent intermediates differently (a shader compiler contracts a·b + c
// into one fma in one inlined copy of pdf and not in another; a sampler forms f from the h it drew,
// eval from h = normalize(wi + wo)), and each such rounding reaches the result amplified by the
// condition κ of f or pdf at that input (relative_error.h, measured there by perturbing the six
// inputs by 4u): the allowance is that tolerance times (1 + κ), times (1 + κ_f + κ_pdf) for the
// weight. Measured on examples/glsl/ggx.glsl on lavapipe: relative differences up to 7e-6 between
// the record's pdf and pdf at grazing wo (κ ≈ 10 to 100). Real bugs (a missing cosθ, swapped
// arguments, a forgotten Jacobian) are O(1e-2) or more; in binary16, 16u is 0.8 %.
inline constexpr double kConsistencyRoundings = 16.0;
constexpr double consistencyTolerance(DeclaredPrecision p) {
    const double rounding = kConsistencyRoundings * unitRoundoff(p);
    return rounding > 1e-6 ? rounding : 1e-6;
}

// The sampled delta direction must be the mirror of wo to within kDeltaDirectionRoundings·u of the
// model's precision: the model holds wo rounded to its precision (each component within u), and
// mirrors it exactly (sign flips) or by 2(w·n)n − w (a few roundings more), so the distance from
// the mirror of the double wo is within about 4u. 64u leaves room; a wrong mirror (the half
// vector, a flipped x) is off by 1e-2 or more. Measured: 0.54u in float32 (mirror, sign flips).
inline constexpr double kDeltaDirectionRoundings = 64.0;

// A model that samples in precision u holds each sampled direction on a lattice of spacing about
// u per component (its random numbers are rounded to it too). Which cell a direction falls in is
// then decided by that lattice near each cell edge: a direction at polar angle θ is resolved to
// δz/sin θ in θ and δ(x, y)/sin θ in φ, and a sampler that forms cos θ as √(1 − sin²θ) (the
// concentric disk map) holds cos θ only to u/(2 cos θ). A cell's count is off by up to one
// lattice step's mass at each edge, with
//   r_θ = k·u / max(sin θ cos θ, √(k·u)),  r_φ = k·u / max(sin θ, √(k·u)),
// k = kSampleRoundings = 1 (one rounding of the direction), and the floor √(k·u) the resolution at
// the pole and the horizon, where 1 − cos θ and cos²θ are held to u. That mass, p·(r_θ/Δθ +
// r_φ/(sin θ Δφ)) of a cell with probability p (at most p), is added as a standard deviation of
// its expected count. On the 80×160 grid it is below 1e-12 of a cell's mass in double; in float,
// 6e-6 at 45° and 0.4 % in the cells at the pole, whose mass is small; in binary16, 5 % at 45° and
// the whole cell at the pole, where a direction is resolved only to about 1.3°. It makes the
// binary16 chi-square conservative (its p-values of correct samplers sit near 1: 0 rejections in
// 100 seeds at 0.1, validators/false_alarm_test.cpp), the price of not judging structure finer
// than the format holds. Measured without it (10 seeds, N = 1e3 to 1e5, 10 to 80 θ bins): the
// float16 Lambert sampler is rejected 5 to 10 times in 10 from N = 3e3, Blinn-Phong from N = 1e4.
// A pdf that integrates to 0.9 still fails.
inline constexpr double kSampleRoundings = 1.0;

// The expected counts come from the model's own pdf, which in precision u is off by its rounded
// constants (1/π, a normalization: about u each) and by the rounding of its inputs amplified by
// its condition κ (relative_error.h). Those errors are correlated over neighbouring directions
// (the Jensen bias of a sharp cos^n on inputs held to u), so they do not average out in a cell:
// kPdfRoundings·u·(1 + κ), κ averaged over the checked samples that fall in the cell (so taken
// where the lobe is), is added as a standard deviation of the cell's expected count, and summed
// over the cells into the allowance on ∫pdf. In double it is below 1e-12 and not computed; in
// binary16 it is 0.1 % of a flat lobe and, for a cos^1000 lobe, whose value half precision cannot
// hold to better than tens of percent, the whole expected count.
inline constexpr double kPdfRoundings = 2.0;

// Quadrature error allowed in ∫pdf on top of the binomial bound on the sampled fraction: the
// cells are integrated with Gauss-Legendre at a quarter of the lobe width, accurate to 1e-5
// for smooth lobes; 1e-3 also covers lobes at the resolution limit.
inline constexpr double kPdfIntegralTolerance = 1e-3;

// The grids of the samples-only test over the sphere (the upper half tested): 16×64 cells over
// the hemisphere with 1e6 samples (about 1000 a cell; strict), 4×16 with 2e4 samples (about 300).
inline constexpr SphereGrid kReflectanceGridStrict{32, 64}, kReflectanceGridLoose{8, 16};

// A region of the samples-only test holds at least this many samples: the z-test's normal
// approximation of a sum of that many weights (and of their spread's estimate) is then good to
// the tails the Šidák level reaches; the false-alarm rate is measured in
// validators/samples_only_test.cpp.
inline constexpr double kMinSamplesPerRegion = 100.0;

ValidationResult validateSampling(const ModelHandle& model, const ValidatorConfig& config);

// The chi-square p-value of one incidence alone (used by the false-alarm measurement):
// `samples` draws from stream `seed` at wo, on a thetaBins × 2·thetaBins grid.
double samplingPValue(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                      std::uint64_t samples, int thetaBins);

}  // namespace shadecheck
