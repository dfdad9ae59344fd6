// The Cook-Torrance microfacet BRDF (Cook & Torrance 1982, "A Reflectance Model for Computer
// Graphics", ACM TOG 1(1):7-24) in the normalised form of Walter et al. 2007, eq. 20:
//
//     f(wi, wo) = D(h) G(wi, wo, h) F(wi·h) / (4 cosθi cosθo),   h = normalize(wi + wo),
//
// with policies for D ∈ {Beckmann, GGX} (microfacet.h), G ∈ {V-cavity, Smith separable, Smith
// height-correlated} (masking.h) and F ∈ {exact dielectric, exact conductor, Schlick}
// (fresnel_policy.h). F is evaluated at the microfacet angle wi·h (= wo·h), not at θi or θo.
// Cook & Torrance's D carried 1/(π m² cos⁴θ) with f = F D G/(π cosθi cosθo); with the D
// normalised so that ∫ D cosθh dωh = 1 the constant is 1/4 (Walter eq. 20).
//
// | parameter | kind  | range        | default | meaning                                  |
// |-----------|-------|--------------|---------|------------------------------------------|
// | alpha     | scalar| [1e-4, 1]    | 0.3     | the distribution's α (Beckmann rms slope; GGX α) |
// | eta       | scalar| [1, 4]       | 1.5     | dielectric Fresnel: relative IOR        |
// | n, k      | color | [0.01, 10], [0, 100] | gold | conductor Fresnel: complex IOR   |
// | f0        | color | [0, 1]       | gold F0 | Schlick Fresnel: reflectance at normal incidence |
//
// Single scattering only: light that would scatter again between microfacets is lost, so the
// albedo with F = 1 is below 1 (markedly so for rough surfaces) and no preset is lossless.
// Sampling draws visible normals (both D offer them) and reflects wo about h.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "models/fresnel_policy.h"
#include "models/masking.h"
#include "models/microfacet.h"
#include "models/model.h"

namespace shadecheck {

template <typename T, template <typename> class Distribution, typename Masking, template <typename> class Fresnel>
struct CookTorranceModel {
    using Scalar = T;
    Distribution<T> distribution;
    Fresnel<T> fresnel;

    static ModelInfo info() {
        ModelInfo m;
        m.name = "cook-torrance-" + std::string(Distribution<T>::kName) + "-" + std::string(Masking::kName) +
                 "-" + std::string(Fresnel<T>::kName);
        m.summary = "Cook-Torrance microfacet BRDF, " + std::string(Distribution<T>::kName) + " D, " +
                    std::string(Masking::kName) + " G, " + std::string(Fresnel<T>::kName) + " Fresnel";
        m.citation = "Cook & Torrance 1982, ACM TOG 1(1):7-24, normalised as Walter et al. 2007 eq. 20; D: " +
                     std::string(Distribution<T>::kCitation) + "; G: " + std::string(Masking::kCitation) +
                     "; F: " + std::string(Fresnel<T>::kCitation);
        m.formula = "f = D(h) G(wi, wo, h) F(wi.h) / (4 cos(theta_i) cos(theta_o)), h = normalize(wi + wo)";
        m.claims = {.reciprocal = true, .energyConserving = true, .isotropic = true};
        m.tags = {"glossy", "microfacet", "cook-torrance"};
        return m;
    }

    static std::vector<ParameterSpec> schema() {
        std::vector<ParameterSpec> s = Distribution<T>::schema();
        for (auto& spec : Fresnel<T>::schema()) s.push_back(spec);
        return s;
    }

    static std::vector<Preset> presets() {
        auto with = [](ParameterSet values, double alpha) { return values.set("alpha", alpha); };
        ParameterSet typical = Fresnel<T>::typical();
        std::vector<Preset> p = {
            {"typical", with(typical, 0.3), false, ""},
            {"smooth", with(typical, 0.05), false, ""},
            {"rough", with(typical, 1.0), false, "single scattering loses much energy at alpha = 1"}};
        for (Preset white : Fresnel<T>::whitePresets()) {
            for (auto [suffix, alpha] : {std::pair{"", 0.3}, std::pair{"-rough", 1.0}}) {
                Preset q = white;
                q.name += suffix;
                q.values.set("alpha", alpha);
                p.push_back(q);
            }
        }
        if constexpr (requires { Fresnel<T>::otherPresets(); })
            for (const Preset& other : Fresnel<T>::otherPresets()) p.push_back(other);
        return p;
    }

    static CookTorranceModel fromParameters(const ParameterSet& p) {
        return {Distribution<T>::fromParameters(p), Fresnel<T>::fromParameters(p)};
    }

    // The microfacet cosine wi·h = wo·h is computed as |wi + wo|/2 (since |wi + wo|² = 2 + 2 wi·wo):
    // symmetric in wi and wo to the last bit, and exact where a dot product with h would cancel
    // (wi ≈ −wo near the horizon, where h ≈ n and wo·h ≪ 1). h is sum times one reciprocal:
    // one division instead of three, for one more rounding (half an ulp) per component.
    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        Vec3<T> sum = wi + wo;
        T sumLength = length(sum);
        Mask<T> valid = (wi.z > T(0)) & (wo.z > T(0)) & (sumLength > T(0));
        const T divisor = select(valid, sumLength, T(1));
        Vec3<T> h;
        if constexpr (kNarrowFormat<T>) h = sum / divisor;  // 1/|sum| may overflow
        else h = sum * (T(1) / divisor);
        T cosThetaD = select(valid, T(0.5) * sumLength, T(1));
        T value = saturateToFormat(distribution.D(h) * Masking::visibility(distribution, wi, wo, h, cosThetaD));
        return fresnel(cosThetaD) * select(valid, value, T(0));
    }

    // h comes from microfacetNormalPdf; the map h → wi = reflect(wo, h) has Jacobian
    // 1/(4 wo·h) (Walter 2007, eq. 14).
    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const {
        if (!(wo.z > T(0)) || !(wi.z > T(0))) return T(0);
        Vec3<T> h = halfVector(wi, wo);
        T woDotH = dot(wo, h);
        if (!(woDotH > T(0))) return T(0);
        return saturateToFormat(microfacetNormalPdf(distribution, wo, h) / (T(4) * woDotH));
    }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> h = sampleMicrofacetNormal(distribution, wo, u);
        if (!(dot(wo, h) > T(0))) return std::nullopt;
        Vec3<T> wi = reflect(wo, h);
        return makeSample(wi, eval(wi, wo), pdf(wi, wo), Lobe::Glossy);
    }
};

template <typename T> using CookTorranceBeckmannVCavityDielectric = CookTorranceModel<T, BeckmannDistribution, VCavityMasking, DielectricFresnel>;
template <typename T> using CookTorranceBeckmannVCavityConductor = CookTorranceModel<T, BeckmannDistribution, VCavityMasking, ConductorFresnel>;
template <typename T> using CookTorranceBeckmannVCavitySchlick = CookTorranceModel<T, BeckmannDistribution, VCavityMasking, SchlickFresnel>;
template <typename T> using CookTorranceBeckmannSmithSeparableDielectric = CookTorranceModel<T, BeckmannDistribution, SmithSeparableMasking, DielectricFresnel>;
template <typename T> using CookTorranceBeckmannSmithSeparableConductor = CookTorranceModel<T, BeckmannDistribution, SmithSeparableMasking, ConductorFresnel>;
template <typename T> using CookTorranceBeckmannSmithSeparableSchlick = CookTorranceModel<T, BeckmannDistribution, SmithSeparableMasking, SchlickFresnel>;
template <typename T> using CookTorranceBeckmannSmithCorrelatedDielectric = CookTorranceModel<T, BeckmannDistribution, SmithCorrelatedMasking, DielectricFresnel>;
template <typename T> using CookTorranceBeckmannSmithCorrelatedConductor = CookTorranceModel<T, BeckmannDistribution, SmithCorrelatedMasking, ConductorFresnel>;
template <typename T> using CookTorranceBeckmannSmithCorrelatedSchlick = CookTorranceModel<T, BeckmannDistribution, SmithCorrelatedMasking, SchlickFresnel>;
template <typename T> using CookTorranceGgxVCavityDielectric = CookTorranceModel<T, GgxDistribution, VCavityMasking, DielectricFresnel>;
template <typename T> using CookTorranceGgxVCavityConductor = CookTorranceModel<T, GgxDistribution, VCavityMasking, ConductorFresnel>;
template <typename T> using CookTorranceGgxVCavitySchlick = CookTorranceModel<T, GgxDistribution, VCavityMasking, SchlickFresnel>;
template <typename T> using CookTorranceGgxSmithSeparableDielectric = CookTorranceModel<T, GgxDistribution, SmithSeparableMasking, DielectricFresnel>;
template <typename T> using CookTorranceGgxSmithSeparableConductor = CookTorranceModel<T, GgxDistribution, SmithSeparableMasking, ConductorFresnel>;
template <typename T> using CookTorranceGgxSmithSeparableSchlick = CookTorranceModel<T, GgxDistribution, SmithSeparableMasking, SchlickFresnel>;
template <typename T> using CookTorranceGgxSmithCorrelatedDielectric = CookTorranceModel<T, GgxDistribution, SmithCorrelatedMasking, DielectricFresnel>;
template <typename T> using CookTorranceGgxSmithCorrelatedConductor = CookTorranceModel<T, GgxDistribution, SmithCorrelatedMasking, ConductorFresnel>;
template <typename T> using CookTorranceGgxSmithCorrelatedSchlick = CookTorranceModel<T, GgxDistribution, SmithCorrelatedMasking, SchlickFresnel>;
template <typename T> using CookTorranceGgxSmithCorrelatedSchlickDielectric = CookTorranceModel<T, GgxDistribution, SmithCorrelatedMasking, SchlickDielectricFresnel>;

}  // namespace shadecheck
