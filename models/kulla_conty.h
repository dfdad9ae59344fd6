// GGX with Kulla-Conty multiple-scattering compensation (Kulla & Conty 2017, "Revisiting
// Physically Based Shading at Imageworks", SIGGRAPH PBS course, §2.2): the single-scattering
// Cook-Torrance lobe (GGX, height-correlated Smith, F = 1) plus the diffuse-like lobe
//
//     f_ms(wi, wo) = (1 − E(μo)) (1 − E(μi)) / (π (1 − E_avg)),   E_avg = 2∫ E(μ) μ dμ,
//
// which returns exactly the energy single scattering loses: ∫ (f_ss + f_ms) cosθi dωi = 1 for
// every wo, an analytic identity as long as E_avg is the average of the same E that f_ms uses.
// E(μ) = ∫ f_ss cosθi dωi is tabulated at construction, in double, by quadrature over the half
// vector, on 65 nodes uniform in μ^(1/4), and interpolated (Catmull-Rom) in μ^(1/4); E_avg is integrated exactly
// for that interpolant. The furnace is then 1 up to the interpolation error of E at μo (between
// nodes only: ≤ 3e-5 for α ≥ 0.05, 1.4e-3 near μ = 1e-4 at α = 1e-4; see kulla_conty_test).
//
// | parameter | kind  | range     | default | meaning         |
// |-----------|-------|-----------|---------|-----------------|
// | alpha     | scalar| [1e-4, 1] | 0.3     | GGX roughness α |
//
// Sampling picks the single-scattering lobe (visible normals) with probability E(μo) and the
// cosine lobe otherwise; pdf is the matching mixture.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "models/gauss_legendre.h"
#include "models/cook_torrance.h"
#include "models/warps.h"

namespace shadecheck {

// Gauss-Legendre nodes and weights on [0, 1] (models/gauss_legendre.h).
inline void gaussLegendreUnit(int n, std::vector<double>& nodes, std::vector<double>& weights) {
    QuadratureRule rule = gaussLegendre(n);
    nodes = std::move(rule.nodes);
    weights = std::move(rule.weights);
}

// Catmull-Rom cubic through p1 (f = 0) and p2 (f = 1), with tangents from the neighbours p0, p3.
template <typename T>
T catmullRom(T p0, T p1, T p2, T p3, T f) {
    return T(0.5) * (T(2) * p1 + (p2 - p0) * f + (T(2) * p0 - T(5) * p1 + T(4) * p2 - p3) * f * f +
                     (T(3) * (p1 - p2) + p3 - p0) * f * f * f);
}

// E at t ∈ [0, 1] (μ = t⁴) from the table: Catmull-Rom in t, clamped to [0, 1] (E ≤ 1 always;
// the cubic may overshoot where E is flat at 1).
template <typename T, std::size_t N>
T interpolateAlbedo(const std::array<T, N>& e, T t) {
    using std::max;
    using std::min;
    constexpr int last = static_cast<int>(N) - 1;
    T x = std::clamp(t, T(0), T(1)) * T(last);
    int k = std::min(static_cast<int>(x), last - 1);
    T f = x - T(k);
    // Past either end the missing neighbour is extrapolated linearly (a repeated end node would
    // flatten the end tangent).
    T before = k > 0 ? e[k - 1] : T(2) * e[k] - e[k + 1];
    T after = k + 2 <= last ? e[k + 2] : T(2) * e[k + 1] - e[k];
    T value = catmullRom(before, e[k], e[k + 1], after, f);
    return min(T(1), max(T(0), value));
}

// E(μ) of GGX single scattering (F = 1, height-correlated Smith) on nodes t_k = k/(N−1),
// μ = t⁴: E rises back to 1 as μ → 0 (height-correlated masking) with an infinite slope at 0,
// and the fourth-root spacing resolves that rise.
struct GgxAlbedoTable {
    static constexpr int kNodes = 65;
    std::array<double, kNodes> albedo{};
    double average = 0;

    // E(μo) = ∫ D(h) G2(wi, wo) (wo·h)/μo dωh over the h whose reflection wi = reflect(wo, h) is
    // above the horizon (dωi = 4 wo·h dωh, Walter 2007 eq. 14). For wo at φ = 0 that region is
    // |φh| ≤ acos(−cotθo cot 2θh), θh ≤ (90° + θo)/2; θh is integrated by Gauss-Legendre on
    // panels refined geometrically toward 0 (the lobe, width ~α) and toward the kink at
    // (90° − θo)/2, φh by Gauss-Legendre on the exact range. Converged to ~1e-11 (5e-7 for the
    // 1e-4-wide lobe of α = 1e-4 toward grazing).
    static double albedoAt(double alpha, double mu) {
        GgxDistribution<double> d{alpha};
        double thetaO = std::acos(mu);
        Vec3<double> wo{std::sin(thetaO), 0, mu};
        double lambdaO = d.Lambda(wo);
        double kink = (kPi<double> / 2 - thetaO) / 2, end = (kPi<double> / 2 + thetaO) / 2;
        std::vector<double> edges = {0, kink, end};
        for (double t = alpha / 4; t < end; t *= 2) edges.push_back(t);
        for (double t = 1e-6; t < 0.1; t *= 4)
            for (double e : {kink - t, kink + t, end - t})
                if (e > 0 && e < end) edges.push_back(e);
        std::sort(edges.begin(), edges.end());
        std::vector<double> tn, tw, pn, pw;
        gaussLegendreUnit(12, tn, tw);
        gaussLegendreUnit(16, pn, pw);
        double sum = 0;
        for (std::size_t p = 0; p + 1 < edges.size(); ++p) {
            double a = edges[p], b = edges[p + 1];
            if (!(b > a)) continue;
            for (std::size_t i = 0; i < tn.size(); ++i) {
                double thetaH = a + (b - a) * tn[i];
                double numerator = -mu * std::cos(2 * thetaH), denominator = wo.x * std::sin(2 * thetaH);
                double phiMax = denominator == 0 ? (numerator < 0 ? kPi<double> : 0.0)
                                                 : std::acos(std::clamp(numerator / denominator, -1.0, 1.0));
                double ring = 0;
                for (std::size_t j = 0; j < pn.size(); ++j) {
                    Vec3<double> h = sphericalDirection(thetaH, phiMax * pn[j]);
                    Vec3<double> wi = reflect(wo, h);
                    if (!(wi.z > 0)) continue;
                    ring += pw[j] * d.D(h) * dot(wo, h) / (1 + lambdaO + d.Lambda(wi));
                }
                sum += (b - a) * tw[i] * std::sin(thetaH) * 2 * phiMax * ring;
            }
        }
        return sum / mu;
    }

    static GgxAlbedoTable compute(double alpha) {
        GgxAlbedoTable t;
        for (int k = 0; k < kNodes; ++k) {
            double s = double(k) / (kNodes - 1);
            t.albedo[k] = std::min(1.0, albedoAt(alpha, std::max(s * s * s * s, 1e-9)));
        }
        // E_avg = 2∫ E μ dμ = 8∫ E(t) t⁷ dt of the interpolated E; on each segment that is a
        // cubic times t⁷, which the 6-point Gauss-Legendre rule (exact to degree 11) integrates
        // exactly (up to the clamp at 1, which only touches E within rounding of 1).
        std::vector<double> x, w;
        gaussLegendreUnit(6, x, w);
        for (int k = 0; k + 1 < kNodes; ++k) {
            double t0 = double(k) / (kNodes - 1), t1 = double(k + 1) / (kNodes - 1);
            for (std::size_t q = 0; q < x.size(); ++q) {
                double s = t0 + (t1 - t0) * x[q];
                t.average += (t1 - t0) * w[q] * 8 * interpolateAlbedo(t.albedo, s) * std::pow(s, 7);
            }
        }
        return t;
    }
};

template <typename T>
struct GgxKullaContyModel {
    using Scalar = T;
    using SingleScattering = CookTorranceGgxSmithCorrelatedSchlick<T>;
    SingleScattering single;
    std::array<T, GgxAlbedoTable::kNodes> albedo{};
    T averageAlbedo{};

    static ModelInfo info() {
        ModelInfo m;
        m.name = "cook-torrance-ggx-kulla-conty";
        m.summary = "GGX (height-correlated Smith, F = 1) with Kulla-Conty multiple-scattering compensation";
        m.citation = "Kulla & Conty 2017, SIGGRAPH PBS course (Revisiting Physically Based Shading at Imageworks)";
        m.formula = "f = D G F / (4 cos(theta_i) cos(theta_o)) + (1 - E(mu_o)) (1 - E(mu_i)) / (pi (1 - E_avg)), F = 1";
        m.claims = {.reciprocal = true, .energyConserving = true, .isotropic = true};
        m.tags = {"glossy", "microfacet", "multiple-scattering"};
        return m;
    }

    static std::vector<ParameterSpec> schema() { return GgxDistribution<T>::schema(); }

    static std::vector<Preset> presets() {
        const char* note = "F = 1 with multiple-scattering compensation: the furnace gives 1";
        return {{"typical", ParameterSet{}.set("alpha", 0.3), true, note},
                {"smooth", ParameterSet{}.set("alpha", 0.05), true, note},
                {"rough", ParameterSet{}.set("alpha", 1.0), true, note}};
    }

    static GgxKullaContyModel make(double alpha) {
        GgxKullaContyModel m;
        m.single = {GgxDistribution<T>{convertScalar<T>(alpha)}, SchlickFresnel<T>{Rgb<T>(T(1))}};
        GgxAlbedoTable table = GgxAlbedoTable::compute(alpha);
        for (int k = 0; k < GgxAlbedoTable::kNodes; ++k) m.albedo[k] = convertScalar<T>(table.albedo[k]);
        m.averageAlbedo = convertScalar<T>(table.average);
        return m;
    }

    static GgxKullaContyModel fromParameters(const ParameterSet& p) { return make(p.scalar("alpha")); }

    // E(μ) by Catmull-Rom interpolation in μ^(1/4).
    T albedoAt(T mu) const {
        using std::sqrt;
        return interpolateAlbedo(albedo, sqrt(sqrt(std::clamp(mu, T(0), T(1)))));
    }

    // When single scattering loses (almost) nothing, E_avg → 1 and so do E(μo), E(μi): the ratio
    // (1 − E)²/(1 − E_avg) → 0, and the floor on the denominator keeps it from 0/0.
    T multipleScattering(const Vec3<T>& wi, const Vec3<T>& wo) const {
        using std::max;
        T lost = max(T(1) - averageAlbedo, T(1e-12));
        T value = (T(1) - albedoAt(wo.z)) * (T(1) - albedoAt(wi.z)) * invPi<T>() / lost;
        return select((wi.z > T(0)) & (wo.z > T(0)), value, T(0));
    }

    Rgb<T> eval(const Vec3<T>& wi, const Vec3<T>& wo) const {
        return single.eval(wi, wo) + Rgb<T>(multipleScattering(wi, wo));
    }

    T pdf(const Vec3<T>& wi, const Vec3<T>& wo) const {
        if (!(wo.z > T(0)) || !(wi.z > T(0))) return T(0);
        T p = albedoAt(wo.z);
        return p * single.pdf(wi, wo) + (T(1) - p) * cosineHemispherePdf(wi.z);
    }

    std::optional<BrdfSample<T>> sample(const Vec3<T>& wo, Vec2<T> u, T uLobe) const {
        if (!(wo.z > T(0))) return std::nullopt;
        Vec3<T> wi;
        if (uLobe < albedoAt(wo.z)) {
            Vec3<T> h = sampleMicrofacetNormal(single.distribution, wo, u);
            wi = reflect(wo, h);
        } else {
            wi = sampleCosineHemisphere(u);
        }
        return makeSample(wi, eval(wi, wo), pdf(wi, wo), Lobe::Glossy);
    }
};

}  // namespace shadecheck
