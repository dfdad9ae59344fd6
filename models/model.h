// What a reflection model is: its sample record, its declared claims, and the concept every
// model type satisfies.
//
// A model is a small value type templated on its scalar type T (float for production, double,
// long double as the high-precision reference, a SIMD batch for throughput). One formula, several
// instantiations: never a second hand-written copy of a model.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <optional>
#include <string>
#include <vector>

#include "models/frame.h"
#include "models/parameters.h"
#include "models/rgb.h"
#include "models/vec.h"
#include "models/warps.h"

namespace shadecheck {

// Which kind of lobe produced a sample.
enum class Lobe { Diffuse, Glossy, Delta };

// The result of importance sampling wi for a given wo.
//
// For a delta lobe, `pdf` is 1 by convention (a discrete probability, not a density), `f` is the
// delta's weight divided by cosθi, and `weight` is the reflectance carried along the ray.
// Otherwise `weight` = f·cosθi/pdf.
template <typename T>
struct BrdfSample {
    Vec3<T> wi;
    Rgb<T> f;
    T pdf{};
    Rgb<T> weight;
    Lobe lobe = Lobe::Glossy;

    bool isDelta() const { return lobe == Lobe::Delta; }
};

// The properties a model claims; validators turn a matching result into a pass and a mismatch
// into a failure (or an unexpected pass).
struct Claims {
    bool reciprocal = true;        // f(wi, wo) = f(wo, wi)
    bool energyConserving = true;  // ∫ f cosθi dωi ≤ 1 for every wo
    bool isotropic = true;         // f unchanged by rotating wi and wo together about the normal
    bool hasDeltaLobe = false;     // part of f is a Dirac delta (never seen by eval or pdf)
};

// Where a model's sampling density is known. Every built-in model and plugin has pdf(wi, wo); a
// BRDF Explorer isFunc sampler reports the density of each direction it draws and nothing more:
// its pdf(wi, wo) is NaN, and the validators judge it from its samples alone.
enum class SamplerDensity { Function, AtSamplesOnly };

// Static description: what a model is called, where its formula comes from, what it claims.
struct ModelInfo {
    std::string name;      // registry key, lower-case with dashes: "cook-torrance-ggx-..."
    std::string summary;   // one line: what the model is for
    std::string citation;  // paper and equation the formula follows
    std::string formula;   // f(wi, wo) in plain text, as the tests check it
    Claims claims;
    std::vector<std::string> tags;  // for selection: "diffuse", "microfacet", "lecture", ...
    SamplerDensity samplerDensity = SamplerDensity::Function;
};

// A named parameter setting registered with a model. `lossless` marks a configuration that claims
// to lose no energy at any angle (the white furnace must give exactly 1).
struct Preset {
    std::string name;
    ParameterSet values;
    bool lossless = false;
    std::string note;
};

// The shape every model type satisfies. `fromParameters` expects values already validated
// against `schema()` (see validateParameters).
template <typename M>
concept ReflectionModel = requires(const M model, Vec3<typename M::Scalar> w,
                                   Vec2<typename M::Scalar> u, typename M::Scalar uLobe,
                                   const ParameterSet& values) {
    typename M::Scalar;
    { M::info() } -> std::same_as<ModelInfo>;
    { M::schema() } -> std::same_as<std::vector<ParameterSpec>>;
    { M::presets() } -> std::same_as<std::vector<Preset>>;
    { M::fromParameters(values) } -> std::same_as<M>;
    { model.eval(w, w) } -> std::same_as<Rgb<typename M::Scalar>>;
    { model.pdf(w, w) } -> std::same_as<typename M::Scalar>;
    { model.sample(w, u, uLobe) } -> std::same_as<std::optional<BrdfSample<typename M::Scalar>>>;
};

// Builds a sample record for a non-delta lobe from f and pdf; no sample when the pdf is 0, when wi
// is below the horizon (the sampling routine fell off the hemisphere), or when a finite f over
// the pdf overflows T: the pdf underflowed to a subnormal (a half vector at the horizon of a
// sharp lobe, e.g. Beckmann's tan²θh = −α² ln u at u → 0, gives pdf ≈ 1e-44 in float), and a
// direction of no representable probability is no sample in that precision either. A non-finite
// f still makes a sample, so the finiteness validator sees it.
template <typename T>
std::optional<BrdfSample<T>> makeSample(const Vec3<T>& wi, const Rgb<T>& f, T pdf, Lobe lobe) {
    using std::isfinite;
    if (!(pdf > T(0)) || !(wi.z > T(0))) return std::nullopt;
    const Rgb<T> weight = f * (wi.z / pdf);
    const bool overflowed = isfinite(f.r) && isfinite(f.g) && isfinite(f.b) &&
                            !(isfinite(weight.r) && isfinite(weight.g) && isfinite(weight.b));
    if (overflowed) return std::nullopt;
    return BrdfSample<T>{wi, f, pdf, weight, lobe};
}

// Diffuse-like models sample the cosine-weighted hemisphere: pdf = cosθi/π for wo above the
// surface, and the sample built from the model's own eval.
template <typename T>
T cosineSamplingPdf(const Vec3<T>& wi, const Vec3<T>& wo) {
    return wo.z > T(0) ? std::max(wi.z, T(0)) * invPi<T>() : T(0);
}

template <typename T, typename Model>
std::optional<BrdfSample<T>> sampleCosineWeighted(const Model& model, const Vec3<T>& wo, Vec2<T> u) {
    if (!(wo.z > T(0))) return std::nullopt;
    Vec3<T> wi = sampleCosineHemisphere(u);
    return makeSample(wi, model.eval(wi, wo), cosineSamplingPdf(wi, wo), Lobe::Diffuse);
}

}  // namespace shadecheck
