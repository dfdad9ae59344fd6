// Phong's cosine-power lobe about the mirror direction (Phong 1975, "Illumination for Computer
// Generated Pictures", CACM 18(6)), in the three forms the lecture and its successors use.
//
// cos θRV = R(wi)·wo where R(wi) is wi mirrored about the normal; it equals wi·R(wo).
//
// | form        | registry name     | f(wi, wo)                        | claims                   |
// |-------------|-------------------|----------------------------------|--------------------------|
// | Lecture     | phong-lecture     | ks cos^ke θRV / cosθi            | neither reciprocal nor energy-conserving |
// | Reciprocal  | phong             | ks cos^ke θRV                    | reciprocal only          |
// | Normalized  | phong-normalized  | ks (ke+2)/(2π) cos^ke θRV        | reciprocal, energy-conserving |
//
// The lecture writes the radiance Lr,s = Li ks cos^ke θRV; dividing by the cosθi of the
// reflection equation gives its BRDF. The (ke+2)/(2π) factor (Lewis 1994, "Making Shaders More
// Physically Plausible", CGF 13(2)) makes the albedo exactly ks at normal incidence and below it
// elsewhere (Lafortune & Willems 1994).
//
// | parameter | kind  | range    | default | meaning                 |
// |-----------|-------|----------|---------|-------------------------|
// | ks        | color | [0, 1]   | 0.5     | specular coefficient    |
// | ke        | scalar| [0, 1e6] | 32      | Phong exponent          |
#pragma once

#include <cmath>

#include "models/model.h"
#include "models/pow.h"
#include "models/warps.h"

namespace shadecheck {

// Normalized is Phong's (ke+2)/(2π) and Blinn-Phong's real-time (ke+8)/(8π); NormalizedExact is
// Blinn-Phong's exact normal-incidence normalization (blinn_phong.h), for Blinn-Phong only.
enum class LobeForm { Lecture, Reciprocal, Normalized, NormalizedExact };

// Sampling shared by the Phong forms: a cosine-power lobe about the mirror direction of wo.
template <typename T>
Vec3<T> samplePhongLobe(const Vec3<T>& wo, Vec2<T> u, T exponent) {
    Frame<T> frame = Frame<T>::fromNormal(reflectAboutNormal(wo));
    return frame.toWorld(sampleCosinePowerLobe(u, exponent));
}

template <typename T>
T phongLobePdf(const Vec3<T>& wi, const Vec3<T>& wo, T exponent) {
    if (!(wo.z > T(0)) || !(wi.z > T(0))) return T(0);
    return cosinePowerLobePdf(dot(reflectAboutNormal(wo), wi), exponent);
}

template <typename T, LobeForm Form, typename Pow = LibraryPow>
struct PhongModel {
    static_assert(Form != LobeForm::NormalizedExact, "the exact normalization is Blinn-Phong's");
    using Scalar = T;
    Rgb<T> ks{T(0.5)};
    T ke = T(32);

    static ModelInfo info() {
        ModelInfo m;
        m.citation = "Phong 1975, CACM 18(6):311-317";
        m.tags = {"glossy", "phong", "lecture"};
        if constexpr (Form == LobeForm::Lecture) {
            m.name = "phong-lecture";
            m.summary = "Phong's lobe exactly as the lecture writes it (radiance form)";
            m.formula = "f = ks * max(0, R(wi).wo)^ke / cos(theta_i)";
            m.claims = {.reciprocal = false, .energyConserving = false, .isotropic = true};
        } else if constexpr (Form == LobeForm::Reciprocal) {
            m.name = "phong";
            m.summary = "Phong's lobe as a reciprocal BRDF";
            m.formula = "f = ks * max(0, R(wi).wo)^ke";
            m.claims = {.reciprocal = true, .energyConserving = false, .isotropic = true};
        } else {
            m.name = "phong-normalized";
            m.summary = "energy-normalized Phong lobe";
            m.citation += "; normalization (ke+2)/(2pi): Lewis 1994, CGF 13(2)";
            m.formula = "f = ks * (ke + 2) / (2 pi) * max(0, R(wi).wo)^ke";
            m.claims = {.reciprocal = true, .energyConserving = true, .isotropic = true};
        }
        m.name += Pow::suffix();
        return m;
    }

    static std::vector<ParameterSpec> schema() {
        return {{"ks", ParameterKind::Color, 0.0, 1.0, Rgb<double>(0.5), "specular coefficient"},
                {"ke", ParameterKind::Scalar, 0.0, 1e6, Rgb<double>(32.0), "Phong exponent"}};
    }

    static std::vector<Preset> presets() {
        std::vector<Preset> p = {
            {"typical", ParameterSet{}.set("ks", Rgb<double>(0.5)).set("ke", 32.0), false, ""},
            {"broad", ParameterSet{}.set("ks", Rgb<double>(0.9)).set("ke", 1.0), false, ""},
            {"sharp", ParameterSet{}.set("ks", Rgb<double>(0.9)).set("ke", 1000.0), false, ""}};
        return p;
    }

    static PhongModel fromParameters(const ParameterSet& p) {
        return {rgbCast<T>(p.color("ks")), convertScalar<T>(p.scalar("ke"))};
    }

    // The scalar factor multiplying ks.
    T lobe(const Vec3<T>& wi, const Vec3<T>& wo) const {
        using std::max;
        T cosAlpha = max(dot(reflectAboutNormal(wi), wo), T(0));
        T value = Pow::pow(cosAlpha, ke);
        if constexpr (Form == LobeForm::Lecture) value = value / wi.z;
        if constexpr (Form == LobeForm::Normalized) value = value * (ke + T(2)) * T(0.5) * invPi<T>();
        return select((wi.z > T(0)) & (wo.z > T(0)), value, T(0));
    }

    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const { return ks * lobe(wi, wo); }

    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const { return phongLobePdf(wi, wo, ke); }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi = samplePhongLobe(wo, u, ke);
        return makeSample(wi, eval(wi, wo), pdf(wi, wo), Lobe::Glossy);
    }
};

template <typename T>
using PhongLecture = PhongModel<T, LobeForm::Lecture>;
template <typename T>
using Phong = PhongModel<T, LobeForm::Reciprocal>;
template <typename T>
using PhongNormalized = PhongModel<T, LobeForm::Normalized>;
template <typename T>
using PhongNormalizedPolyPow35 = PhongModel<T, LobeForm::Normalized, PolynomialPow<3, 5>>;

}  // namespace shadecheck
