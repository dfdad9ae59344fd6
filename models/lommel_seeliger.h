// Lommel-Seeliger single-scattering reflection of a dusty half-space: the law of the lunar
// surface, which makes an eye-lit disk uniformly bright (the lecture's full Moon).
//
// f = (w/4π) / (cosθi + cosθo) (Seeliger 1888). It is the single-scattering core of Hapke's
// bidirectional reflectance (Hapke 1981, JGR 86:3039): H = 1, P = 1 and no opposition surge.
//
// Energy: the directional albedo has the closed form
//   E(μo) = ∫ f cosθi dωi = (w/2) (1 − μo ln((1 + μo)/μo)),
// which rises from (w/2)(1 − ln 2) = 0.153 w at normal incidence to w/2 at grazing. It never
// exceeds w/2 ≤ 1/2, so the model conserves energy (and loses at least half of it: single
// scattering only).
//
// | parameter | kind  | range  | default | meaning                   |
// |-----------|-------|--------|---------|---------------------------|
// | w         | color | [0, 1] | 0.8     | single-scattering albedo  |
#pragma once

#include "models/model.h"
#include "models/warps.h"

namespace shadecheck {

template <typename T>
struct LommelSeeliger {
    using Scalar = T;
    Rgb<T> w{convertScalar<T>(0.8)};

    static ModelInfo info() {
        return {"lommel-seeliger",
                "single scattering in a dusty half-space (the lunar surface)",
                "Seeliger 1888; Hapke 1981, JGR 86:3039 (single-scattering term)",
                "f = w / (4 pi) / (cos(theta_i) + cos(theta_o))",
                {.reciprocal = true, .energyConserving = true, .isotropic = true},
                {"diffuse", "planetary", "lecture"}};
    }

    static std::vector<ParameterSpec> schema() {
        return {{"w", ParameterKind::Color, 0.0, 1.0, Rgb<double>(0.8), "single-scattering albedo"}};
    }

    static std::vector<Preset> presets() {
        return {{"typical", ParameterSet{}.set("w", Rgb<double>(0.8, 0.7, 0.6)), false, ""},
                {"white", ParameterSet{}.set("w", Rgb<double>(1.0)), false,
                 "w = 1 still loses energy: the albedo is at most 1/2"}};
    }

    static LommelSeeliger fromParameters(const ParameterSet& p) { return {rgbCast<T>(p.color("w"))}; }

    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        auto above = (wi.z > T(0)) & (wo.z > T(0));
        // The sum is positive whenever `above`; the select keeps 1/0 out of the other lanes.
        T sum = select(above, wi.z + wo.z, T(1));
        T scale = select(above, T(0.25) * invPi<T>() / sum, T(0));
        return w * scale;
    }

    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const { return cosineSamplingPdf(wi, wo); }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T /*uLobe*/) const {
        return sampleCosineWeighted(*this, wo, u);
    }
};

}  // namespace shadecheck
