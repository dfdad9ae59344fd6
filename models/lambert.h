// Lambert's ideal diffuse reflector: f = kd/π (Lambert 1760, "Photometria").
//
// | parameter | kind  | range  | default | meaning                          |
// |-----------|-------|--------|---------|----------------------------------|
// | kd        | color | [0, 1] | 0.8     | diffuse reflectance (the albedo) |
#pragma once

#include "models/model.h"
#include "models/warps.h"

namespace shadecheck {

template <typename T>
struct Lambert {
    using Scalar = T;
    Rgb<T> kd{T(0.8)};

    static ModelInfo info() {
        return {"lambert",
                "ideal diffuse (matte) reflection",
                "Lambert 1760, Photometria; f = kd/pi",
                "f = kd / pi",
                {.reciprocal = true, .energyConserving = true, .isotropic = true},
                {"diffuse", "lecture"}};
    }

    static std::vector<ParameterSpec> schema() {
        return {{"kd", ParameterKind::Color, 0.0, 1.0, Rgb<double>(0.8), "diffuse reflectance"}};
    }

    static std::vector<Preset> presets() {
        return {{"typical", ParameterSet{}.set("kd", Rgb<double>(0.8, 0.5, 0.3)), false, ""},
                {"white", ParameterSet{}.set("kd", Rgb<double>(1.0)), true,
                 "kd = 1 reflects all energy: the white furnace gives exactly 1"}};
    }

    static Lambert fromParameters(const ParameterSet& p) { return {rgbCast<T>(p.color("kd"))}; }

    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        T scale = select((wi.z > T(0)) & (wo.z > T(0)), invPi<T>(), T(0));
        return kd * scale;
    }

    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const { return cosineSamplingPdf(wi, wo); }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T /*uLobe*/) const {
        return sampleCosineWeighted(*this, wo, u);
    }
};

}  // namespace shadecheck
