// POV-Ray 3.7's classic finish (diffuse with brilliance, phong, specular/roughness, metallic) as
// a BRDF for one light, so the validators can judge POV-Ray's own illumination model.
//
// POV-Ray adds, per light of colour Li, the radiance terms of Trace::ComputeOneDiffuseLight
// (shared/reference/povray-3.7-shading.md §2.4; N = normal, L = toward the light, D = the eye ray):
//   diffuse   k (N·L)^brilliance C ⊙ Li                  (the plain N·L when brilliance = 1)
//   phong     p c^phong_size Hc, c = R_v·L, R_v = D − 2(D·N)N, where c > 0; 0 when
//             phong_size ≥ 60 and c ≤ 0.0008
//   specular  s c^(1/roughness) Hc, c = N·Ĥ, Ĥ = norm(L − D), where c > 0
//   Hc = Li ⊙ (1 + m (1 − F)(C − 1)), F = clamp(0.014567225/(x − 1.12)² − 0.011612903, 0, 1),
//        x = acos(N·L)/(π/2) (the light's angle, not the view's)
// and drops the light entirely when N·L < 1e-10. In the local frame wi = L and wo = −D, and the
// BRDF is the sum divided by Li cosθi: f = [k cos^b θi C + (I_p + I_s) tint] / cosθi.
// Ambient, emission and reflection are not per-light terms and are not part of f.
//
// These terms exist once: `lightRadiance` is what both this BRDF's `eval` and the renderer's
// `povray` integrator (render/povray_integrator.cpp) compute per light, so the validators judge
// the very formula the POV-Ray reference comparison checks.
//
// Claims: not reciprocal (the 1/cosθi, brilliance and the light-angle metallic F are all
// asymmetric), not energy-conserving (a heuristic with no normalization), isotropic.
//
// Sampling: a mixture. One lobe is chosen with uLobe, in proportion to diffuse·max(C), phong
// and specular: the diffuse lobe draws wi from cos^brilliance θi about the normal (the cosine
// hemisphere at the default brilliance 1; exact for any brilliance, since f cosθi ∝ cos^b θi
// there), phong from c^phong_size about the mirror direction of wo, specular a half vector from
// cos^(1/roughness) θh. The pdf is always the mixture's, whichever lobe drew the sample.
//
// | parameter  | kind   | range    | default | meaning (POV-Ray keyword)                        |
// |------------|--------|----------|---------|--------------------------------------------------|
// | pigment    | color  | [0, 1]   | 1       | pigment colour C (POV's own default is black)    |
// | diffuse    | scalar | [0, 1]   | 0.6     | diffuse                                          |
// | brilliance | scalar | [0, 10]  | 1       | brilliance                                       |
// | phong      | scalar | [0, 1]   | 0       | phong                                            |
// | phong_size | scalar | [0, 1e3] | 40      | phong_size                                       |
// | specular   | scalar | [0, 1]   | 0       | specular                                         |
// | roughness  | scalar | [0, 1]   | 0.05    | roughness, stored as the exponent 1/roughness; 0 gives exponent 0 as in POV-Ray |
// | metallic   | scalar | [0, 1]   | 0       | metallic (POV's bare `metallic` means 1)         |
//
// The defaults are Create_Finish's (§2.5). The ranges are POV-Ray's documented useful ranges;
// values stored through the `albedo` keyword can exceed them (phong albedo 1 with phong_size 40
// stores 20.5), so a scene loader builds the struct directly, using the *FromAlbedo helpers.
#pragma once

#include <algorithm>
#include <cmath>

#include "models/model.h"
#include "models/phong.h"
#include "models/warps.h"

namespace shadecheck {

// POV-Ray's `albedo` keyword (§2.5): the coefficient stored for `diffuse albedo k`, `phong albedo
// k` and `specular albedo k`. Each makes the term's integral over light directions at normal
// view equal k·π, as the plain diffuse term with brilliance 1 has.
inline double povrayDiffuseFromAlbedo(double k, double brilliance) { return k * (brilliance + 1) / 2; }
inline double povrayPhongFromAlbedo(double k, double phongSize) { return k * (phongSize + 1) / 2; }
inline double povraySpecularFromAlbedo(double k, double exponent) {
    return k * (exponent + 2) / (4 * (2 - std::exp2(-exponent / 2)));
}

// POV-Ray's roughness keyword is stored as its reciprocal; roughness 0 is stored as exponent 0
// ("Zero roughness used").
inline double povraySpecularExponent(double roughness) { return roughness > 0 ? 1 / roughness : 0; }

// POV-Ray's empirical metallic Fresnel curve F(x), x = acos(cosAngle)/(π/2) (§2.4): 0 head-on,
// 1 at grazing. The highlights take the light's angle, metallic reflection the view's (§4.2).
template <typename T>
T povrayMetallicFresnel(T cosAngle) {
    using std::acos;
    T x = acos(clampTo(cosAngle, T(-1), T(1))) / (T(0.5) * pi<T>());
    return clamp01(convertScalar<T>(0.014567225) / sqr(x - convertScalar<T>(1.12)) - convertScalar<T>(0.011612903));
}

// The metallic tint 1 + m(1 − F)(C − 1), per channel of the pigment C: 1 when m is 0.
template <typename T>
Rgb<T> povrayMetallicTint(T metallic, T cosAngle, const Rgb<T>& pigment) {
    T scale = selectComputed(metallic > T(0), [&] { return metallic * (T(1) - povrayMetallicFresnel(cosAngle)); }, T(0));
    return perChannel(pigment, [&](T c) { return T(1) + scale * (c - T(1)); });
}

// One light at a surface point, in any one frame (the local shading frame for the BRDF, world
// space for the renderer).
template <typename T>
struct PovrayLightGeometry {
    Vec3<T> normal;    // N, facing the viewer (§2.1)
    Vec3<T> toLight;   // L, unit
    Vec3<T> toViewer;  // V = −D, unit
    Vec3<T> halfway;   // any positive multiple of the half vector: L + V, or a constant one (§2.4)

    // R_v·L, R_v = D − 2(D·N)N the mirror direction of the eye ray.
    T cosMirror() const {
        Vec3<T> eye = -toViewer;
        return dot(eye - (T(2) * dot(eye, normal)) * normal, toLight);
    }
    // N·Ĥ; 0 when the half vector vanishes (POV-Ray then skips the term).
    T cosHalf() const {
        T halfLength = length(halfway);
        return select(halfLength > T(0), dot(halfway, normal) / halfLength, T(0));
    }
};

// The terms a caller knows every finish it shades to lack (the renderer compiled for a scene's
// features): one left out is skipped, and is one whose value would change nothing.
struct PovrayTermsUsed {
    bool brilliance = true;  // some brilliance ≠ 1
    bool highlights = true;  // some phong or specular > 0
    bool metallic = true;    // some metallic > 0
};

template <typename T>
struct PovrayFinish {
    using Scalar = T;
    Rgb<T> pigment{T(1)};
    T diffuse = convertScalar<T>(0.6);
    T brilliance = T(1);
    T phong = T(0);
    T phongSize = T(40);
    T specular = T(0);
    T specularExponent = T(20);  // 1/roughness
    T metallic = T(0);

    // POV-Ray's EPSILON: lights with N·L below it are skipped (§2.4 step 2).
    static T backFaceEpsilon() { return convertScalar<T>(1e-10); }

    static ModelInfo info() {
        return {"povray-finish",
                "POV-Ray 3.7 classic finish (diffuse, brilliance, phong, specular, metallic)",
                "POV-Ray 3.7.0.10, backend/render/trace.cpp, Trace::ComputeOneDiffuseLight; "
                "shared/reference/povray-3.7-shading.md section 2.4",
                "f = [diffuse cos^brilliance(theta_i) C + (phong c_R^phong_size + specular "
                "(n.h)^(1/roughness)) (1 + metallic (1 - F(theta_i)) (C - 1))] / cos(theta_i)",
                {.reciprocal = false, .energyConserving = false, .isotropic = true},
                {"povray", "heuristic", "lecture"}};
    }

    static std::vector<ParameterSpec> schema() {
        return {{"pigment", ParameterKind::Color, 0.0, 1.0, Rgb<double>(1.0), "pigment colour"},
                {"diffuse", ParameterKind::Scalar, 0.0, 1.0, Rgb<double>(0.6), "diffuse"},
                {"brilliance", ParameterKind::Scalar, 0.0, 10.0, Rgb<double>(1.0), "brilliance"},
                {"phong", ParameterKind::Scalar, 0.0, 1.0, Rgb<double>(0.0), "phong"},
                {"phong_size", ParameterKind::Scalar, 0.0, 1e3, Rgb<double>(40.0), "phong_size"},
                {"specular", ParameterKind::Scalar, 0.0, 1.0, Rgb<double>(0.0), "specular"},
                {"roughness", ParameterKind::Scalar, 0.0, 1.0, Rgb<double>(0.05),
                 "roughness (exponent 1/roughness)"},
                {"metallic", ParameterKind::Scalar, 0.0, 1.0, Rgb<double>(0.0), "metallic"}};
    }

    static std::vector<Preset> presets() {
        Rgb<double> orange(0.9, 0.5, 0.2);
        Rgb<double> gold(1.0, 0.78, 0.34);
        return {{"typical", ParameterSet{}.set("pigment", orange), false, "POV-Ray's default finish"},
                {"phong", ParameterSet{}.set("pigment", orange).set("phong", 0.9).set("phong_size", 40.0),
                 false, "phong 0.9 phong_size 40"},
                {"specular",
                 ParameterSet{}.set("pigment", orange).set("specular", 0.8).set("roughness", 0.02),
                 false, "specular 0.8 roughness 0.02"},
                {"metallic",
                 ParameterSet{}.set("pigment", gold).set("phong", 0.9).set("specular", 0.8).set("metallic", 1.0),
                 false, "phong 0.9 specular 0.8 metallic"},
                {"brilliance", ParameterSet{}.set("pigment", orange).set("brilliance", 2.0), false,
                 "brilliance 2"},
                {"sharp-phong",
                 ParameterSet{}.set("pigment", orange).set("phong", 1.0).set("phong_size", 200.0), false,
                 "phong_size >= 60: the c <= 0.0008 cut-off applies"}};
    }

    static PovrayFinish fromParameters(const ParameterSet& p) {
        return {rgbCast<T>(p.color("pigment")),
                convertScalar<T>(p.scalar("diffuse")),
                convertScalar<T>(p.scalar("brilliance")),
                convertScalar<T>(p.scalar("phong")),
                convertScalar<T>(p.scalar("phong_size")),
                convertScalar<T>(p.scalar("specular")),
                convertScalar<T>(povraySpecularExponent(p.scalar("roughness"))),
                convertScalar<T>(p.scalar("metallic"))};
    }

    // The metallic highlight tint, F of the light's angle (§2.4).
    Rgb<T> highlightTint(T cosThetaI) const { return povrayMetallicTint(metallic, cosThetaI, pigment); }

    // What Trace::ComputeOneDiffuseLight adds for a light of unit colour that is in front of the
    // surface (§2.4): k cos^b θi C + (I_p + I_s) tint. cosThetaI is N·L, which the caller has
    // already (it decides whether the light counts). `highlights` false drops I_p and I_s, as
    // POV-Ray does for shadowless lights (§3.4).
    template <PovrayTermsUsed Used = PovrayTermsUsed{}>
    Rgb<T> lightRadiance(T cosThetaI, const PovrayLightGeometry<T>& g, bool highlights = true) const {
        using std::max;
        T cosPower = cosThetaI;
        if constexpr (Used.brilliance)
            cosPower = selectComputed(
                brilliance != T(1), [&] { return powSharedExponent(cosThetaI, brilliance); }, cosThetaI);
        Rgb<T> radiance = pigment * (diffuse * cosPower);
        if constexpr (Used.highlights) {
            if (!highlights) return radiance;
            // The cosines and powers only where a coefficient is non-zero (scalar code skips them).
            T phongTerm = selectComputed(phong > T(0), [&] {
                T cosMirror = g.cosMirror();
                auto phongCut = (phongSize >= T(60)) & (cosMirror <= convertScalar<T>(0.0008));
                return selectComputed((cosMirror > T(0)) & !phongCut,
                                      [&] { return phong * powSharedExponent(max(cosMirror, T(0)), phongSize); }, T(0));
            }, T(0));
            T specularTerm = selectComputed(specular > T(0), [&] {
                T cosHalf = g.cosHalf();
                return selectComputed(
                    cosHalf > T(0), [&] { return specular * powSharedExponent(max(cosHalf, T(0)), specularExponent); },
                    T(0));
            }, T(0));
            Rgb<T> tint = Used.metallic ? highlightTint(cosThetaI) : Rgb<T>(T(1));
            radiance = radiance + tint * (phongTerm + specularTerm);
        }
        return radiance;
    }

    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        auto lit = (wi.z >= backFaceEpsilon()) & (wo.z > T(0));
        T cosThetaI = select(lit, wi.z, T(1));  // keeps 1/0 and pow of negatives out of the unlit lanes
        PovrayLightGeometry<T> g{{T(0), T(0), T(1)}, wi, wo, wi + wo};
        return lightRadiance(cosThetaI, g) * select(lit, T(1) / cosThetaI, T(0));
    }

    struct LobeChoice {
        T diffuse, phong, specular;
    };

    // Lobe selection probabilities; all zero when the finish reflects nothing.
    LobeChoice lobeProbabilities() const {
        T weightDiffuse = diffuse * maxChannel(pigment);
        T total = weightDiffuse + phong + specular;
        if (!(total > T(0))) return {T(0), T(0), T(0)};
        return {weightDiffuse / total, phong / total, specular / total};
    }

    static T specularLobePdf(const Vec3<T>& wi, const Vec3<T>& wo, T exponent) {
        Vec3<T> h = halfVector(wi, wo);
        T woDotH = dot(wo, h);
        if (!(woDotH > T(0))) return T(0);
        return cosinePowerLobePdf(h.z, exponent) / (T(4) * woDotH);
    }

    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const {
        if (!(wo.z > T(0)) || !(wi.z > T(0))) return T(0);
        LobeChoice p = lobeProbabilities();
        T result = T(0);
        if (p.diffuse > T(0)) result += p.diffuse * cosinePowerLobePdf(wi.z, brilliance);
        if (p.phong > T(0)) result += p.phong * phongLobePdf(wi, wo, phongSize);
        if (p.specular > T(0)) result += p.specular * specularLobePdf(wi, wo, specularExponent);
        return result;
    }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T uLobe) const {
        if (!(wo.z > T(0))) return std::nullopt;
        LobeChoice p = lobeProbabilities();
        Vec3<T> wi;
        Lobe lobe = Lobe::Glossy;
        if (uLobe < p.diffuse) {
            wi = sampleCosinePowerLobe(u, brilliance);
            lobe = Lobe::Diffuse;
        } else if (uLobe < p.diffuse + p.phong) {
            wi = samplePhongLobe(wo, u, phongSize);
        } else if (p.specular > T(0)) {
            Vec3<T> h = sampleCosinePowerLobe(u, specularExponent);
            if (!(dot(wo, h) > T(0))) return std::nullopt;
            wi = reflect(wo, h);
        } else {
            return std::nullopt;
        }
        return makeSample(wi, eval(wi, wo), pdf(wi, wo), lobe);
    }
};

}  // namespace shadecheck
