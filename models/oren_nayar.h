// Oren-Nayar rough diffuse reflection (the lecture's dusty Moon), in two forms: the qualitative
// model of Oren & Nayar 1994 and Fujii's energy-preserving variant.
//
// | form        | registry name      | f(wi, wo)                                 | claims |
// |-------------|--------------------|-------------------------------------------|--------|
// | Qualitative | oren-nayar         | ρ/π (A + B max(0, cos Δφ) sin α tan β)    | reciprocal, isotropic; *not* energy-conserving |
// | Fujii       | oren-nayar-fujii   | ρ/π (A_F + B_F s/t)                       | reciprocal, isotropic, energy-conserving |
//
// Qualitative model: Oren & Nayar 1994, "Generalization of Lambert's Reflectance Model",
// SIGGRAPH, eq. 30: A = 1 − 0.5σ²/(σ²+0.33), B = 0.45σ²/(σ²+0.09), α = max(θi, θo),
// β = min(θi, θo). Its albedo exceeds 1 near grazing for small σ (1.00715 at 85° for σ = 0.25,
// shared/reference/brdf-data-and-values.md §5.3), so it does not claim energy conservation.
//
// The product cos Δφ · sin α · tan β is computed without angles: cos Δφ · sinθi sinθo is the
// tangential dot product wi.xy·wo.xy, and sin α tan β = sinθi sinθo / cos β with
// cos β = max(cosθi, cosθo). So the term is max(0, wi.xy·wo.xy) / max(cosθi, cosθo): no acos,
// no tan, and no 0/0 at the normal.
//
// Fujii variant: Fujii 2012, "A tiny improvement of Oren-Nayar reflectance model", in the
// normalization of Portsmouth, Kutz & Hill 2024 ("EON", arXiv:2410.18026):
// s = wi·wo − cosθi cosθo (= the tangential product above), t = max(cosθi, cosθo) where s > 0
// and 1 otherwise,
// A_F = 1/(1 + c1 σ), B_F = σ A_F, c1 = 1/2 − 2/(3π). Its albedo rises monotonically to exactly
// 1 at grazing (E(μ) = A_F + B_F G(μ)/π, G(0) = π/2 − 2/3), so it conserves energy for ρ ≤ 1.
// Its σ is a roughness in [0, 1], not the slope deviation of the qualitative model.
//
// | parameter | kind   | range      | default | meaning                                        |
// |-----------|--------|------------|---------|------------------------------------------------|
// | rho       | color  | [0, 1]     | 0.8     | diffuse reflectance of the facets              |
// | sigma     | scalar | [0, π/2]   | 0.25    | qualitative: std. deviation of the facet slope angle, radians |
// | sigma     | scalar | [0, 1]     | 0.5     | Fujii: roughness                               |
//
// σ ∈ [0, π/2] for the qualitative model: σ is the standard deviation of an angle between a
// facet and the mean surface, which cannot exceed π/2; beyond it A and B barely change
// (A → 1/2, B → 0.45). Fujii's form keeps f ≥ 0 only for σ ≤ 1 (A_F + B_F s ≥ A_F (1 − σ)).
#pragma once

#include <algorithm>
#include <cmath>

#include "models/model.h"
#include "models/warps.h"

namespace shadecheck {

enum class OrenNayarForm { Qualitative, Fujii };

template <typename T, OrenNayarForm Form>
struct OrenNayarModel {
    using Scalar = T;
    Rgb<T> rho{convertScalar<T>(0.8)};
    T a = T(1);  // A (or A_F)
    T b = T(0);  // B (or B_F)

    static constexpr double kMaxSigma =
        Form == OrenNayarForm::Qualitative ? std::numbers::pi / 2 : 1.0;

    static T coefficientA(T sigma) {
        if constexpr (Form == OrenNayarForm::Qualitative) {
            T s2 = sigma * sigma;
            return T(1) - T(0.5) * s2 / (s2 + convertScalar<T>(0.33));
        } else {
            return T(1) / (T(1) + fujiiC1() * sigma);
        }
    }

    static T coefficientB(T sigma) {
        if constexpr (Form == OrenNayarForm::Qualitative) {
            T s2 = sigma * sigma;
            return convertScalar<T>(0.45) * s2 / (s2 + convertScalar<T>(0.09));
        } else {
            return sigma * coefficientA(sigma);
        }
    }

    static T fujiiC1() { return T(0.5) - T(2) / (T(3) * pi<T>()); }

    static OrenNayarModel make(const Rgb<T>& rho, T sigma) {
        return {rho, coefficientA(sigma), coefficientB(sigma)};
    }

    static ModelInfo info() {
        ModelInfo m;
        m.tags = {"diffuse", "rough-diffuse"};
        if constexpr (Form == OrenNayarForm::Qualitative) {
            m.name = "oren-nayar";
            m.summary = "rough diffuse reflection (qualitative Oren-Nayar)";
            m.citation = "Oren & Nayar 1994, SIGGRAPH, eq. 30 (qualitative model)";
            m.formula =
                "f = rho/pi * (A + B * max(0, cos(phi_i - phi_o)) * sin(alpha) * tan(beta)), "
                "A = 1 - 0.5 s^2/(s^2 + 0.33), B = 0.45 s^2/(s^2 + 0.09), "
                "alpha = max(theta_i, theta_o), beta = min(theta_i, theta_o)";
            m.claims = {.reciprocal = true, .energyConserving = false, .isotropic = true};
        } else {
            m.name = "oren-nayar-fujii";
            m.summary = "rough diffuse reflection, Fujii's energy-preserving Oren-Nayar";
            m.citation = "Fujii 2012, A tiny improvement of Oren-Nayar reflectance model; "
                         "normalization: Portsmouth, Kutz & Hill 2024, EON, arXiv:2410.18026";
            m.formula = "f = rho/pi * (A + B * s/t), s = wi.wo - cos_i cos_o, "
                        "t = s > 0 ? max(cos_i, cos_o) : 1, A = 1/(1 + (1/2 - 2/(3 pi)) sigma), "
                        "B = sigma A";
            m.claims = {.reciprocal = true, .energyConserving = true, .isotropic = true};
        }
        return m;
    }

    static std::vector<ParameterSpec> schema() {
        double sigmaDefault = Form == OrenNayarForm::Qualitative ? 0.25 : 0.5;
        return {{"rho", ParameterKind::Color, 0.0, 1.0, Rgb<double>(0.8), "diffuse reflectance"},
                {"sigma", ParameterKind::Scalar, 0.0, kMaxSigma, Rgb<double>(sigmaDefault),
                 Form == OrenNayarForm::Qualitative
                     ? "standard deviation of the facet slope angle (radians)"
                     : "roughness"}};
    }

    static std::vector<Preset> presets() {
        auto at = [](Rgb<double> rho, double sigma) {
            return ParameterSet{}.set("rho", rho).set("sigma", sigma);
        };
        if constexpr (Form == OrenNayarForm::Qualitative) {
            return {{"typical", at(Rgb<double>(0.8, 0.6, 0.4), 0.25), false, ""},
                    {"table-sigma-0.25", at(Rgb<double>(1.0), 0.25), false,
                     "albedo exceeds 1 near grazing (reference §5.3)"},
                    {"table-sigma-0.5", at(Rgb<double>(1.0), 0.5), false, "reference §5.3"},
                    {"table-sigma-1", at(Rgb<double>(1.0), 1.0), false, "reference §5.3"}};
        } else {
            return {{"typical", at(Rgb<double>(0.8, 0.6, 0.4), 0.5), false, ""},
                    {"table-sigma-0.5", at(Rgb<double>(1.0), 0.5), false, "reference §5.3"},
                    {"table-sigma-1", at(Rgb<double>(1.0), 1.0), false,
                     "albedo reaches exactly 1 only at grazing"}};
        }
    }

    static OrenNayarModel fromParameters(const ParameterSet& p) {
        return make(rgbCast<T>(p.color("rho")), convertScalar<T>(p.scalar("sigma")));
    }

    // The factor multiplying ρ/π.
    T shape(const Vec3<T>& wi, const Vec3<T>& wo) const {
        using std::max;
        T tangential = wi.x * wo.x + wi.y * wo.y;  // cos Δφ sinθi sinθo
        T maxCos = max(wi.z, wo.z);
        T value;
        if constexpr (Form == OrenNayarForm::Qualitative) {
            value = a + b * max(tangential, T(0)) / maxCos;
        } else {
            // A_F + B_F·s ≥ A_F(1 − σ) ≥ 0 in exact arithmetic; at σ = 1 and grazing back-scatter
            // it is 0 and rounding can take it below: clamp to the exact value's sign.
            value = max(a + b * select(tangential > T(0), tangential / maxCos, tangential), T(0));
        }
        return select((wi.z > T(0)) & (wo.z > T(0)), value, T(0));
    }

    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const { return rho * (shape(wi, wo) * invPi<T>()); }

    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const { return cosineSamplingPdf(wi, wo); }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T /*uLobe*/) const {
        return sampleCosineWeighted(*this, wo, u);
    }
};

template <typename T>
using OrenNayar = OrenNayarModel<T, OrenNayarForm::Qualitative>;
template <typename T>
using OrenNayarFujii = OrenNayarModel<T, OrenNayarForm::Fujii>;

}  // namespace shadecheck
