// Blinn's half-vector variant of Phong's lobe (Blinn 1977, "Models of Light Reflection for
// Computer Synthesized Pictures", SIGGRAPH), cos θHN = h·n with h = normalize(wi + wo).
//
// | form        | registry name          | f(wi, wo)                     | claims                 |
// |-------------|------------------------|-------------------------------|------------------------|
// | Lecture     | blinn-phong-lecture    | ks cos^ke θHN / cosθi         | neither reciprocal nor energy-conserving |
// | Reciprocal  | blinn-phong            | ks cos^ke θHN                 | reciprocal only        |
// | Normalized  | blinn-phong-normalized | ks (ke+8)/(8π) cos^ke θHN     | reciprocal; *not* energy-conserving |
// | NormalizedExact | blinn-phong-normalized-exact | ks (ke+2)(ke+4)/(8π(2^(−ke/2)+ke)) cos^ke θHN | reciprocal, energy-conserving |
//
// Normalization: (ke+8)/(8π) is the factor of Akenine-Möller, Haines & Hoffman, "Real-Time
// Rendering" 3rd ed. (2008), §7.6, eq. 7.49. It is chosen because it is the standard one in
// real-time shading code, not because it is exact: it approximates the normalization of the
// Blinn-Phong lobe and overshoots, giving an albedo of 1.075 at normal incidence for ke = 10
// (shared/reference/brdf-data-and-values.md §5.2). The model therefore claims reciprocity only,
// and the energy validator shows by how much it exceeds 1. NormalizedExact divides by the lobe's
// exact albedo at normal incidence (derived at exactNormalization), where the albedo is largest:
// exactly ks there and below it elsewhere, so it claims energy conservation; the trade axis
// "blinn-phong-normalization" times the two side by side.
//
// Same parameters as Phong: ks (color, [0,1], 0.5) and ke (scalar, [0, 1e6], 32).
#pragma once

#include <cmath>

#include "models/model.h"
#include "models/pow.h"
#include "models/phong.h"
#include "models/warps.h"

namespace shadecheck {

template <typename T, LobeForm Form, typename Pow = LibraryPow>
struct BlinnPhongModel {
    using Scalar = T;
    Rgb<T> ks{T(0.5)};
    T ke = T(32);
    T normalization = convertScalar<T>(exactNormalization(32.0));  // used by LobeForm::NormalizedExact

    static ModelInfo info() {
        ModelInfo m;
        m.citation = "Blinn 1977, SIGGRAPH 11(2):192-198";
        m.tags = {"glossy", "phong", "lecture"};
        if constexpr (Form == LobeForm::Lecture) {
            m.name = "blinn-phong-lecture";
            m.summary = "Blinn-Phong exactly as the lecture writes it (radiance form)";
            m.formula = "f = ks * max(0, h.n)^ke / cos(theta_i)";
            m.claims = {.reciprocal = false, .energyConserving = false, .isotropic = true};
        } else if constexpr (Form == LobeForm::Reciprocal) {
            m.name = "blinn-phong";
            m.summary = "Blinn-Phong as a reciprocal BRDF";
            m.formula = "f = ks * max(0, h.n)^ke";
            m.claims = {.reciprocal = true, .energyConserving = false, .isotropic = true};
        } else if constexpr (Form == LobeForm::Normalized) {
            m.name = "blinn-phong-normalized";
            m.summary = "Blinn-Phong with the real-time (ke+8)/(8pi) normalization";
            m.citation += "; normalization: Real-Time Rendering 3rd ed., eq. 7.49";
            m.formula = "f = ks * (ke + 8) / (8 pi) * max(0, h.n)^ke";
            m.claims = {.reciprocal = true, .energyConserving = false, .isotropic = true};
        } else {
            m.name = "blinn-phong-normalized-exact";
            m.summary = "Blinn-Phong with the exact normalization: albedo ks at normal incidence";
            m.citation += "; exact normalization: Giesen 2009, 'The Blinn-Phong normalization zoo'";
            m.formula = "f = ks * (ke + 2)(ke + 4) / (8 pi (2^(-ke/2) + ke)) * max(0, h.n)^ke";
            m.claims = {.reciprocal = true, .energyConserving = true, .isotropic = true};
        }
        m.name += Pow::suffix();
        return m;
    }

    static std::vector<ParameterSpec> schema() { return PhongModel<T, LobeForm::Reciprocal, Pow>::schema(); }
    static std::vector<Preset> presets() {
        std::vector<Preset> p = PhongModel<T, LobeForm::Reciprocal, Pow>::presets();
        if constexpr (Form == LobeForm::NormalizedExact)
            p.push_back({"white", ParameterSet{}.set("ks", Rgb<double>(1.0)).set("ke", 32.0), false,
                         "ks = 1: the albedo at normal incidence is exactly 1, and below 1 elsewhere"});
        return p;
    }

    // ke at most half of T's largest value, so that ke + 8 stays finite: 32752 in binary16, a
    // no-op in float and double.
    static BlinnPhongModel fromParameters(const ParameterSet& p) {
        using std::min;
        const double largest = static_cast<double>(std::numeric_limits<LaneType<T>>::max()) / 2.0;
        const double ke = min(p.scalar("ke"), largest);
        return {rgbCast<T>(p.color("ks")), convertScalar<T>(ke), convertScalar<T>(exactNormalization(ke))};
    }

    // ∫ cos^ke θh cosθi dωi at normal incidence is 8π(2^(−ke/2) + ke)/((ke + 2)(ke + 4)), exactly
    // (substitute θi = 2θh: cosθi = 2cos²θh − 1 and dωi = 4cosθh dωh); its reciprocal makes the
    // albedo there exactly ks. Formed once per parameter set, in double.
    static double exactNormalization(double ke) {
        return (ke + 2.0) * (ke + 4.0) / (8.0 * kPi<double> * (std::exp2(-0.5 * ke) + ke));
    }

    // cos^ke θH = (cos²θH)^(ke/2) with cos²θH = sum.z²/|sum|², sum = wi + wo: no square root.
    // sum.z > 0 wherever the lobe is not masked to zero (wi.z > 0 and wo.z > 0).
    T lobe(const Vec3<T>& wi, const Vec3<T>& wo) const {
        Vec3<T> sum = wi + wo;
        T value;
        if constexpr (kNarrowFormat<T>) {
            // binary16: |sum|² may underflow (see length()) and cos²θH rounds to 1 near the peak,
            // so cos^ke θH is formed from sin²θH, which stays exact (warps.h).
            const Vec3<T> h = sum / length(sum);
            value = cosinePowerFromSine2(h.x * h.x + h.y * h.y, ke);
        } else {
            T cos2ThetaH = sum.z * sum.z / mulAdd(sum.x, sum.x, mulAdd(sum.y, sum.y, sum.z * sum.z));
            value = Pow::pow(cos2ThetaH, T(0.5) * ke);
        }
        if constexpr (Form == LobeForm::Lecture) value = value / wi.z;
        // 1/(8π) formed in the lane type: a constant, so for batches the whole factor is computed
        // once per loop, not reloaded and recomputed per evaluation.
        if constexpr (Form == LobeForm::Normalized)
            value = value * ((ke + T(8)) * convertScalar<T>(LaneType<T>(0.125) * kInvPi<LaneType<T>>));
        if constexpr (Form == LobeForm::NormalizedExact) value = value * normalization;
        return select((wi.z > T(0)) & (wo.z > T(0)), value, T(0));
    }

    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const { return ks * lobe(wi, wo); }

    // h is drawn from (ke+1)/(2π) cos^ke θh; the change of variables h → wi = reflect(wo, h)
    // divides by 4|wo·h| (Walter et al. 2007, eq. 14).
    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const {
        if (!(wo.z > T(0)) || !(wi.z > T(0))) return T(0);
        Vec3<T> h = halfVector(wi, wo);
        T woDotH = dot(wo, h);
        if (!(woDotH > T(0))) return T(0);
        return saturateToFormat(cosinePowerLobePdf(h, ke) / (T(4) * woDotH));
    }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> h = sampleCosinePowerLobe(u, ke);
        Vec3<T> wi = reflect(wo, h);
        return makeSample(wi, eval(wi, wo), pdf(wi, wo), Lobe::Glossy);
    }
};

template <typename T>
using BlinnPhongLecture = BlinnPhongModel<T, LobeForm::Lecture>;
template <typename T>
using BlinnPhong = BlinnPhongModel<T, LobeForm::Reciprocal>;
template <typename T>
using BlinnPhongNormalized = BlinnPhongModel<T, LobeForm::Normalized>;
template <typename T>
using BlinnPhongNormalizedExact = BlinnPhongModel<T, LobeForm::NormalizedExact>;

// Fast variants: the same lobes with a polynomial pow (models/pow.h), to be validated and timed
// beside the exact ones.
template <typename T>
using BlinnPhongNormalizedPolyPow24 = BlinnPhongModel<T, LobeForm::Normalized, PolynomialPow<2, 4>>;
template <typename T>
using BlinnPhongNormalizedPolyPow35 = BlinnPhongModel<T, LobeForm::Normalized, PolynomialPow<3, 5>>;
template <typename T>
using BlinnPhongNormalizedPolyPow47 = BlinnPhongModel<T, LobeForm::Normalized, PolynomialPow<4, 7>>;

}  // namespace shadecheck
