// Fresnel terms as policies for microfacet models: each holds its parameters, declares their
// schema and presets, and evaluates F at the cosine of the angle between the light direction and
// the microfacet normal.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "models/conductors.h"
#include "models/fresnel.h"
#include "models/model.h"

namespace shadecheck {

// Exact unpolarised dielectric reflectance, relative IOR eta ∈ [1, 4].
template <typename T>
struct DielectricFresnel {
    static constexpr std::string_view kName = "dielectric";
    static constexpr std::string_view kCitation = "exact dielectric Fresnel (Born & Wolf 1.5.2)";
    T eta;
    T inverseEta;  // 1/eta, formed once per parameter set, never per evaluation

    DielectricFresnel(T relativeIor = T(1.5)) : eta(relativeIor), inverseEta(T(1) / relativeIor) {}

    static std::vector<ParameterSpec> schema() {
        return {{"eta", ParameterKind::Scalar, 1.0, 4.0, Rgb<double>(1.5), "relative index of refraction"}};
    }
    static DielectricFresnel fromParameters(const ParameterSet& p) {
        return DielectricFresnel(convertScalar<T>(p.scalar("eta")));
    }
    static ParameterSet typical() { return ParameterSet{}.set("eta", 1.5); }
    // F = 1 is out of reach of a dielectric; there is no white setting.
    static std::vector<Preset> whitePresets() { return {}; }

    Rgb<T> operator()(T cosThetaD) const { return Rgb<T>(fresnelDielectric(cosThetaD, eta, inverseEta)); }
};

// Exact conductor reflectance for n + ik per RGB channel; defaults are gold (conductors.h).
template <typename T>
struct ConductorFresnel {
    static constexpr std::string_view kName = "conductor";
    static constexpr std::string_view kCitation = "exact conductor Fresnel (Lagarde 2013 real form)";
    Rgb<T> n = rgbCast<T>(findConductor("gold")->n);
    Rgb<T> k = rgbCast<T>(findConductor("gold")->k);

    static std::vector<ParameterSpec> schema() {
        const ConductorRgb gold = *findConductor("gold");
        return {{"n", ParameterKind::Color, 0.01, 10.0, gold.n, "real part of the complex IOR (default gold)"},
                {"k", ParameterKind::Color, 0.0, 100.0, gold.k, "extinction coefficient (default gold)"}};
    }
    static ConductorFresnel fromParameters(const ParameterSet& p) {
        return {rgbCast<T>(p.color("n")), rgbCast<T>(p.color("k"))};
    }
    static ParameterSet typical() {
        const ConductorRgb gold = *findConductor("gold");
        return ParameterSet{}.set("n", gold.n).set("k", gold.k);
    }
    // The closest a conductor in range comes to F = 1: n = 0.01, k = 100 gives
    // F0 = ((n−1)² + k²)/((n+1)² + k²) = 1 − 4e-6; not exactly white, so not lossless.
    static std::vector<Preset> whitePresets() {
        return {{"near-white", ParameterSet{}.set("n", Rgb<double>(0.01)).set("k", Rgb<double>(100.0)),
                 false, "n = 0.01, k = 100: F within 4e-6 of 1"}};
    }

    Rgb<T> operator()(T cosThetaD) const { return fresnelConductor(cosThetaD, n, k); }
};

// Schlick 1994 with the reflectance at normal incidence f0 per channel; default gold's F0.
template <typename T>
struct SchlickFresnel {
    static constexpr std::string_view kName = "schlick";
    static constexpr std::string_view kCitation = "Schlick 1994, CGF 13(3), eq. 15";
    Rgb<T> f0 = rgbCast<T>(goldF0());

    static std::vector<ParameterSpec> schema() {
        return {{"f0", ParameterKind::Color, 0.0, 1.0, goldF0(), "reflectance at normal incidence (default gold)"}};
    }
    static SchlickFresnel fromParameters(const ParameterSet& p) { return {rgbCast<T>(p.color("f0"))}; }
    static ParameterSet typical() { return ParameterSet{}.set("f0", goldF0()); }
    static std::vector<Preset> whitePresets() {
        return {{"white", ParameterSet{}.set("f0", Rgb<double>(1.0)), false,
                 "F = 1 exactly: what remains is the energy lost by single scattering"}};
    }

    Rgb<T> operator()(T cosThetaD) const { return fresnelSchlick(cosThetaD, f0); }

    static Rgb<double> goldF0() {
        const ConductorRgb gold = *findConductor("gold");
        return {conductorF0(gold.n.r, gold.k.r), conductorF0(gold.n.g, gold.k.g), conductorF0(gold.n.b, gold.k.b)};
    }
};

// Schlick with the transmitted cosine and total internal reflection (fresnelSchlickDielectric),
// for a relative IOR eta ∈ [0.25, 4]: eta < 1 is the inside of a denser medium (glass seen from
// within is eta = 1/1.5).
template <typename T>
struct SchlickDielectricFresnel {
    static constexpr std::string_view kName = "schlick-dielectric";
    static constexpr std::string_view kCitation =
        "Schlick 1994 eq. 15 at the cosine in the thinner medium, 1 beyond the critical angle";
    T eta = T(1.5);
    T f0 = dielectricF0(T(1.5));

    static std::vector<ParameterSpec> schema() {
        return {{"eta", ParameterKind::Scalar, 0.25, 4.0, Rgb<double>(1.5),
                 "relative index of refraction n_t/n_i (below 1: inside the denser medium)"}};
    }
    static SchlickDielectricFresnel fromParameters(const ParameterSet& p) {
        const T eta = convertScalar<T>(p.scalar("eta"));
        return {eta, dielectricF0(eta)};
    }
    static ParameterSet typical() { return ParameterSet{}.set("eta", 1.5); }
    static std::vector<Preset> whitePresets() { return {}; }
    static std::vector<Preset> otherPresets() {
        return {{"inside-glass", ParameterSet{}.set("eta", 1.0 / 1.5).set("alpha", 0.3), false,
                 "light inside glass: total internal reflection beyond 41.8 degrees"}};
    }

    Rgb<T> operator()(T cosThetaD) const { return Rgb<T>(fresnelSchlickDielectric(cosThetaD, eta, f0)); }
};

}  // namespace shadecheck
