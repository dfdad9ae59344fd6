#include "models/microfacet.h"

#include <gtest/gtest.h>

#include "models/masking.h"
#include "models/test_support.h"

namespace shadecheck {
namespace {

using testing::directionAt;
using testing::integratePolarPanels;

constexpr double kHalfPi = M_PI / 2;

double phiAll(double) { return M_PI; }

// ∫ D(h) cosθh dωh over the hemisphere.
template <typename Distribution>
double projectedNormalIntegral(const Distribution& d, double width) {
    return integratePolarPanels([&](const Vec3<double>& h) { return d.D(h) * h.z; }, width, {kHalfPi}, phiAll);
}

// The part |φh| ≤ φmax(θh) of the h hemisphere where wo·h > 0, for wo at (θo, φ = 0):
// sinθo sinθh cosφ + cosθo cosθh > 0.
struct FacingWo {
    double thetaO;
    double operator()(double thetaH) const {
        double s = std::sin(thetaO) * std::sin(thetaH);
        if (s == 0.0) return M_PI;
        return std::acos(std::clamp(-std::cos(thetaO) * std::cos(thetaH) / s, -1.0, 1.0));
    }
};

// ∫ G1(wo, h) max(0, wo·h) D(h) dωh: cosθo for a masking function consistent with D (Heitz
// 2014, §2, the projected-area constraint). The region wo·h > 0 is integrated exactly in φ, and
// its kink in θh (where it stops being the whole circle, θh = 90° − θo) is a panel edge.
template <typename G1, typename Distribution>
double projectedAreaIntegral(const Distribution& d, G1&& g1, double thetaODegrees, double width,
                             int thetaNodes = 24, int phiNodes = 48) {
    double thetaO = thetaODegrees * M_PI / 180;
    Vec3<double> wo = directionAt(thetaODegrees, 0);
    std::vector<double> breaks = {kHalfPi};
    if (thetaO > 0) breaks.push_back(kHalfPi - thetaO);
    return integratePolarPanels(
        [&](const Vec3<double>& h) { return g1(wo, h) * std::max(0.0, dot(wo, h)) * d.D(h); }, width, breaks,
        FacingWo{thetaO}, thetaNodes, phiNodes);
}

TEST(MicrofacetDistribution, ClosedFormValues) {
    // Walter et al. 2007 eqs. 25 and 33 in their tan θ form, at θh = 0 and 30°.
    Vec3<double> n{0, 0, 1}, h30 = directionAt(30, 70);
    double c = std::cos(M_PI / 6), t2 = std::pow(std::tan(M_PI / 6), 2);
    for (double a : {0.01, 0.3, 1.0}) {
        EXPECT_NEAR(GgxDistribution<double>{a}.D(n), 1 / (M_PI * a * a), 1e-12 / (a * a));
        EXPECT_NEAR(BeckmannDistribution<double>{a}.D(n), 1 / (M_PI * a * a), 1e-12 / (a * a));
        double ggx = a * a / (M_PI * std::pow(c, 4) * std::pow(a * a + t2, 2));
        double beckmann = std::exp(-t2 / (a * a)) / (M_PI * a * a * std::pow(c, 4));
        EXPECT_NEAR(GgxDistribution<double>{a}.D(h30), ggx, 1e-13 * ggx);
        EXPECT_NEAR(BeckmannDistribution<double>{a}.D(h30), beckmann, 1e-13 * beckmann + 1e-300);
    }
    BlinnCosinePowerDistribution<double> blinn{20};
    EXPECT_NEAR(blinn.D(n), 22 / (2 * M_PI), 1e-14);
    EXPECT_NEAR(blinn.D(h30), 22 / (2 * M_PI) * std::pow(c, 20), 1e-14);
    EXPECT_EQ(GgxDistribution<double>{0.3}.D(directionAt(120, 0)), 0.0);
    EXPECT_EQ(BeckmannDistribution<double>{0.3}.D(directionAt(120, 0)), 0.0);
    EXPECT_EQ(blinn.D(directionAt(120, 0)), 0.0);
}

// Gauss-Legendre panels converge geometrically on these smooth lobes: with 12 nodes per panel
// instead of 24 the worst error is 3e-7 (Beckmann, α = 1), with 24 it is below 1e-11. 1e-9 is far
// above that and far below any wrong normalisation constant.
TEST(MicrofacetDistribution, IsNormalised) {
    constexpr double kTolerance = 1e-9;
    for (double a : {1e-4, 0.01, 0.1, 0.5, 1.0}) {
        EXPECT_NEAR(projectedNormalIntegral(GgxDistribution<double>{a}, a / 4), 1.0, kTolerance) << "GGX " << a;
        EXPECT_NEAR(projectedNormalIntegral(BeckmannDistribution<double>{a}, a / 4), 1.0, kTolerance) << "Beckmann " << a;
    }
    for (double ke : {0.0, 1.0, 10.0, 100.0, 2e4, 1e6}) {
        BlinnCosinePowerDistribution<double> d{ke};
        EXPECT_NEAR(projectedNormalIntegral(d, d.equivalentBeckmannAlpha() / 4), 1.0, kTolerance) << "Blinn " << ke;
    }
}

TEST(Smith, LambdaClosedForms) {
    // GGX (Walter eq. 34 as Λ): (−1 + sqrt(1 + α² tan²θ))/2.
    EXPECT_NEAR(GgxDistribution<double>{1.0}.Lambda(directionAt(45, 30)), (std::sqrt(2.0) - 1) / 2, 1e-15);
    EXPECT_NEAR(GgxDistribution<double>{0.5}.Lambda(directionAt(60, 200)), (std::sqrt(1.75) - 1) / 2, 1e-15);
    // Beckmann: a = cotθ/α = 1 gives (erf(1) − 1)/2 + exp(−1)/(2√π).
    double thetaDegrees = std::atan(2.0) * 180 / M_PI;  // cotθ = 0.5 = α
    EXPECT_NEAR(BeckmannDistribution<double>{0.5}.Lambda(directionAt(thetaDegrees, 10)),
                (std::erf(1.0) - 1) / 2 + std::exp(-1.0) / (2 * std::sqrt(M_PI)), 1e-15);
    // The normal is never masked; a horizon direction always is.
    EXPECT_EQ(GgxDistribution<double>{0.5}.Lambda(Vec3<double>{0, 0, 1}), 0.0);
    EXPECT_EQ(BeckmannDistribution<double>{0.5}.Lambda(Vec3<double>{0, 0, 1}), 0.0);
    EXPECT_EQ(GgxDistribution<double>{0.5}.G1(Vec3<double>{1, 0, 0}, Vec3<double>{0, 0, 1}), 0.0);
    EXPECT_EQ(BeckmannDistribution<double>{0.5}.G1(Vec3<double>{1, 0, 0}, Vec3<double>{0, 0, 1}), 0.0);
    // A facet facing away from w is not visible, whatever Λ says.
    EXPECT_EQ(GgxDistribution<double>{0.5}.G1(directionAt(30, 0), directionAt(80, 180)), 0.0);
}

// For downward directions the Smith Λ continues analytically with Λ(−w) = −1 − Λ(w): the
// projected areas seen from w and from −w differ by the geometric cosθ, σ(w) − σ(−w) = cosθ with
// σ(w) = cosθ (1 + Λ(w)) (Heitz 2014; Heitz et al. 2016, "Multiple-Scattering Microfacet
// BSDFs with the Smith Model", eq. 4). Read with |cosθ| for the downward σ, it is the
// "Λ(−μ) = 1 + Λ(μ)" of Falcor's tests. Rounding: ≤ 8 ulps of 1 + Λ.
TEST(Smith, LambdaOfDownwardDirection) {
    for (double a : {0.01, 0.3, 1.0}) {
        for (double theta : {5.0, 30.0, 60.0, 85.0, 89.9}) {
            Vec3<double> w = directionAt(theta, 40);
            GgxDistribution<double> ggx{a};
            BeckmannDistribution<double> beckmann{a};
            auto tolerance = [](double lambda) { return 8 * 2.2e-16 * (1 + std::abs(lambda)); };
            EXPECT_NEAR(ggx.Lambda(-w), -1 - ggx.Lambda(w), tolerance(ggx.Lambda(w))) << a << " " << theta;
            EXPECT_NEAR(beckmann.Lambda(-w), -1 - beckmann.Lambda(w), tolerance(beckmann.Lambda(w))) << a << " " << theta;
        }
    }
}

// Heitz 2014 §2 with the Smith G1: ∫ G1(wo, h) max(0, wo·h) D(h) dωh = cosθo. The
// quadrature converges geometrically: halving its nodes (checked below to move the result by
// less than 2e-6) leaves errors up to 1.3e-6; at full resolution they are below 1e-9. The
// tolerance 1e-7 sits between, far below the effect of any wrong constant in Λ.
TEST(Smith, ProjectedAreaIdentity) {
    constexpr double kTolerance = 1e-7;
    constexpr double kCoarseTolerance = 2e-6;
    for (double a : {0.01, 0.3, 1.0}) {
        for (double thetaO : {0.0, 45.0, 80.0, 89.0}) {
            double cosThetaO = std::cos(thetaO * M_PI / 180);
            GgxDistribution<double> ggx{a};
            BeckmannDistribution<double> beckmann{a};
            auto ggxG1 = [&](const Vec3<double>& w, const Vec3<double>& h) { return ggx.G1(w, h); };
            auto beckmannG1 = [&](const Vec3<double>& w, const Vec3<double>& h) { return beckmann.G1(w, h); };
            double g = projectedAreaIntegral(ggx, ggxG1, thetaO, a / 4);
            double b = projectedAreaIntegral(beckmann, beckmannG1, thetaO, a / 4);
            EXPECT_NEAR(g, projectedAreaIntegral(ggx, ggxG1, thetaO, a / 4, 12, 24), kCoarseTolerance);
            EXPECT_NEAR(b, projectedAreaIntegral(beckmann, beckmannG1, thetaO, a / 4, 12, 24), kCoarseTolerance);
            EXPECT_NEAR(g, cosThetaO, kTolerance) << "GGX alpha " << a << " theta_o " << thetaO;
            EXPECT_NEAR(b, cosThetaO, kTolerance) << "Beckmann alpha " << a << " theta_o " << thetaO;
        }
    }
}

// Blinn's distribution borrows Beckmann's Λ at α = sqrt(2/(n+2)) (Walter 2007 §5.2), so the
// identity holds only approximately, and the error must shrink as n grows (the two D converge).
// Measured worst relative excess over θo ∈ {0, 45°, 80°}: 0.17 at n = 2, 1.3e-2 at n = 20,
// 8e-5 at n = 200 (at 89°: 0.24, 3e-2, 3e-3). It is an excess: Smith masking with this Λ would
// gain energy for small n, which is why the blinn model uses the V-cavity G, as Blinn did.
TEST(Smith, BlinnLambdaIsAnApproximationThatImprovesWithTheExponent) {
    double previous = 1.0;
    for (double ke : {2.0, 20.0, 200.0}) {
        BlinnCosinePowerDistribution<double> d{ke};
        double worst = 0;
        for (double thetaO : {0.0, 45.0, 80.0}) {
            auto g1 = [&](const Vec3<double>& w, const Vec3<double>& h) { return d.G1(w, h); };
            double value = projectedAreaIntegral(d, g1, thetaO, d.equivalentBeckmannAlpha() / 4);
            worst = std::max(worst, value / std::cos(thetaO * M_PI / 180) - 1);
        }
        EXPECT_LT(worst, previous / 5) << "ke " << ke;
        previous = worst;
    }
    EXPECT_LT(previous, 1e-3) << "at ke = 200 the approximation is close";
}

// The V-cavity masking of Cook-Torrance is not the Smith G1 of any of these distributions, but it
// satisfies the same projected-area normalisation (Heitz 2014, abstract and §4: the V-cavity
// microsurface is a valid one for any D), which is what makes Cook-Torrance with it lose, never
// gain, energy.
TEST(VCavity, SatisfiesTheProjectedAreaNormalisation) {
    constexpr double kTolerance = 1e-4;  // the min() kinks the integrand inside panels
    auto g1 = [](const Vec3<double>& w, const Vec3<double>& h) {
        return std::min(1.0, 2 * h.z * w.z / dot(w, h));
    };
    for (double a : {0.3, 1.0}) {
        for (double thetaO : {0.0, 45.0, 80.0}) {
            double cosThetaO = std::cos(thetaO * M_PI / 180);
            double b = projectedAreaIntegral(BeckmannDistribution<double>{a}, g1, thetaO, a / 4, 48, 96);
            double g = projectedAreaIntegral(GgxDistribution<double>{a}, g1, thetaO, a / 4, 48, 96);
            EXPECT_NEAR(b, cosThetaO, kTolerance) << "Beckmann " << a << " " << thetaO;
            EXPECT_NEAR(g, cosThetaO, kTolerance) << "GGX " << a << " " << thetaO;
        }
    }
}

TEST(Masking, FormsAgreeWithTheirDefinitions) {
    GgxDistribution<double> d{0.4};
    Vec3<double> wi = directionAt(70, 10), wo = directionAt(40, 160);
    Vec3<double> h = halfVector(wi, wo);
    double c = dot(wo, h);
    double vc = std::min({1.0, 2 * h.z * wo.z / dot(wo, h), 2 * h.z * wi.z / dot(wi, h)});
    EXPECT_NEAR(VCavityMasking::G(d, wi, wo, h, c), vc, 1e-15);
    auto g1 = [&](const Vec3<double>& w) { return 2 / (1 + std::sqrt(1 + 0.16 * std::pow(std::tan(std::acos(w.z)), 2))); };
    EXPECT_NEAR(SmithSeparableMasking::G(d, wi, wo, h, c), g1(wi) * g1(wo), 1e-14);
    EXPECT_NEAR(SmithSeparableMasking::G(d, wi, wo, h, c), d.G1(wi, h) * d.G1(wo, h), 1e-15);
    double lambda = [&](const Vec3<double>& w) { return 1 / g1(w) - 1; }(wi) + (1 / g1(wo) - 1);
    EXPECT_NEAR(SmithCorrelatedMasking::G(d, wi, wo, h, c), 1 / (1 + lambda), 1e-14);
    // Correlation only ever adds visibility: G2 ≥ G1 G1, equal when one direction is the normal.
    EXPECT_GT(SmithCorrelatedMasking::G(d, wi, wo, h, c), SmithSeparableMasking::G(d, wi, wo, h, c));
    Vec3<double> n{0, 0, 1};
    Vec3<double> hn = halfVector(wi, n);
    double cn = dot(n, hn);
    EXPECT_NEAR(SmithCorrelatedMasking::G(d, wi, n, hn, cn), SmithSeparableMasking::G(d, wi, n, hn, cn), 1e-15);
    // No reflection off a facet seen from behind.
    EXPECT_EQ(VCavityMasking::G(d, wi, wo, h, -c), 0.0);
    EXPECT_EQ(SmithSeparableMasking::G(d, wi, wo, h, -c), 0.0);
    EXPECT_EQ(SmithCorrelatedMasking::G(d, wi, wo, h, -c), 0.0);
}

// The visibility G/(4 cosθi cosθo) of the Smith forms is rewritten for GGX without Λ
// (masking.h); it must stay the same function. Double rounding: a few ulps of 1e-16 against a
// tolerance of 1e-13 relative, over directions from the normal to 89.9°; at 89.99° the Λ form
// itself loses digits to 1 − cos² in tan θ, so the grid stops there. Beckmann (no smithRoot) takes
// the generic path.
TEST(Masking, GgxVisibilityEqualsGOverFourCosines) {
    for (double alpha : {0.05, 0.4, 1.0}) {
        GgxDistribution<double> d{alpha};
        for (double thetaI : {0.0, 30.0, 60.0, 85.0, 89.9})
            for (double thetaO : {5.0, 45.0, 80.0, 89.9}) {
                Vec3<double> wi = directionAt(thetaI, 10), wo = directionAt(thetaO, 100);
                Vec3<double> h = halfVector(wi, wo);
                double c = dot(wo, h), cosines = 4 * wi.z * wo.z;
                double separable = SmithSeparableMasking::G(d, wi, wo, h, c) / cosines;
                double correlated = SmithCorrelatedMasking::G(d, wi, wo, h, c) / cosines;
                EXPECT_NEAR(SmithSeparableMasking::visibility(d, wi, wo, h, c), separable, 1e-13 * separable);
                EXPECT_NEAR(SmithCorrelatedMasking::visibility(d, wi, wo, h, c), correlated, 1e-13 * correlated);
                EXPECT_EQ(SmithCorrelatedMasking::visibility(d, wi, wo, h, -c), 0.0);
            }
    }
    BeckmannDistribution<double> beckmann{0.4};
    Vec3<double> wi = directionAt(70, 10), wo = directionAt(40, 160), h = halfVector(wi, wo);
    double c = dot(wo, h);
    EXPECT_EQ(SmithCorrelatedMasking::visibility(beckmann, wi, wo, h, c),
              SmithCorrelatedMasking::G(beckmann, wi, wo, h, c) / (4 * wi.z * wo.z));
}

// --- sampling ---------------------------------------------------------------------------------

// Upper-tail quantile of the chi-square distribution with k degrees of freedom at significance p,
// by the Wilson-Hilferty cube-root normal approximation (relative error < 1e-3 for k ≥ 30).
double chiSquareCritical(int k, double p) {
    double lo = 0, hi = 10;  // z with P(Z > z) = p, by bisection on 0.5 erfc(z/√2)
    for (int i = 0; i < 100; ++i) {
        double mid = 0.5 * (lo + hi);
        (0.5 * std::erfc(mid / std::sqrt(2.0)) > p ? lo : hi) = mid;
    }
    double z = 0.5 * (lo + hi), c = 2.0 / (9.0 * k);
    return k * std::pow(1 - c + z * std::sqrt(c), 3);
}

// Pearson's chi-square of N sampled normals against the density `pdf` over h, on cells equal in
// u = sinθ/(sinθ + α cosθ) (which spreads any lobe of width α evenly) and in φ; cells expected to
// hold fewer than 5 samples are pooled. Expected counts are N × the pdf's integral over the cell
// (6×6 Gauss-Legendre), so a pdf that does not integrate to 1 fails too.
template <typename Sampler, typename Pdf>
void expectChiSquarePasses(Sampler&& sample, Pdf&& pdf, double alpha, double significance, const std::string& what) {
    constexpr int kThetaCells = 16, kPhiCells = 16, kN = 40000;
    auto thetaOfU = [&](double u) { return u >= 1 ? kHalfPi : std::atan(alpha * u / (1 - u)); };
    std::vector<double> observed(kThetaCells * kPhiCells, 0.0), expected(kThetaCells * kPhiCells, 0.0);
    for (int i = 0; i < kN; ++i) {
        CounterRng rng(0xc41, static_cast<std::uint64_t>(i));
        Vec3<double> h = sample(rng.uniform2<double>());
        ASSERT_GT(h.z, 0.0) << what;
        double s = std::sqrt(h.x * h.x + h.y * h.y);
        double u = s / (s + alpha * h.z);
        double phi = std::atan2(h.y, h.x);
        if (phi < 0) phi += 2 * M_PI;
        int a = std::min(kThetaCells - 1, int(u * kThetaCells)), b = std::min(kPhiCells - 1, int(phi / (2 * M_PI) * kPhiCells));
        observed[a * kPhiCells + b] += 1;
    }
    testing::GaussLegendre gl(6);
    for (int a = 0; a < kThetaCells; ++a) {
        double t0 = thetaOfU(double(a) / kThetaCells), t1 = thetaOfU(double(a + 1) / kThetaCells);
        for (int b = 0; b < kPhiCells; ++b) {
            double p0 = 2 * M_PI * b / kPhiCells, p1 = 2 * M_PI * (b + 1) / kPhiCells, sum = 0;
            for (int i = 0; i < 6; ++i)
                for (int j = 0; j < 6; ++j) {
                    double theta = t0 + (t1 - t0) * gl.nodes[i], phi = p0 + (p1 - p0) * gl.nodes[j];
                    sum += gl.weights[i] * gl.weights[j] * pdf(sphericalDirection(theta, phi)) * std::sin(theta);
                }
            expected[a * kPhiCells + b] = kN * sum * (t1 - t0) * (p1 - p0);
        }
    }
    double chi2 = 0, pooledObserved = 0, pooledExpected = 0;
    int cells = 0;
    for (std::size_t c = 0; c < expected.size(); ++c) {
        if (expected[c] < 5) {
            pooledObserved += observed[c];
            pooledExpected += expected[c];
            continue;
        }
        chi2 += sqr(observed[c] - expected[c]) / expected[c];
        ++cells;
    }
    if (pooledExpected > 0) {
        chi2 += sqr(pooledObserved - pooledExpected) / pooledExpected;
        ++cells;
    }
    ASSERT_GE(cells, 30) << what;
    EXPECT_LT(chi2, chiSquareCritical(cells - 1, significance)) << what << " over " << cells << " cells";
}

// 26 configurations at overall significance 1e-3, Šidák-corrected.
constexpr int kSamplingConfigurations = 26;
const double kPerConfiguration = 1 - std::pow(1 - 1e-3, 1.0 / kSamplingConfigurations);

TEST(MicrofacetSampling, NormalsFollowDCosTheta) {
    for (double a : {0.05, 0.5, 1.0}) {
        GgxDistribution<double> ggx{a};
        BeckmannDistribution<double> beckmann{a};
        expectChiSquarePasses([&](Vec2<double> u) { return ggx.sampleNormal(u); },
                              [&](const Vec3<double>& h) { return ggx.normalPdf(h); }, a, kPerConfiguration,
                              "GGX normals alpha " + std::to_string(a));
        expectChiSquarePasses([&](Vec2<double> u) { return beckmann.sampleNormal(u); },
                              [&](const Vec3<double>& h) { return beckmann.normalPdf(h); }, a, kPerConfiguration,
                              "Beckmann normals alpha " + std::to_string(a));
    }
    for (double ke : {1.0, 50.0}) {
        BlinnCosinePowerDistribution<double> d{ke};
        expectChiSquarePasses([&](Vec2<double> u) { return d.sampleNormal(u); },
                              [&](const Vec3<double>& h) { return d.normalPdf(h); }, d.equivalentBeckmannAlpha(),
                              kPerConfiguration, "Blinn normals ke " + std::to_string(ke));
    }
}

TEST(MicrofacetSampling, VisibleNormalsFollowTheVndf) {
    for (double a : {0.05, 0.5, 1.0}) {
        for (double thetaO : {0.0, 45.0, 85.0}) {
            Vec3<double> wo = directionAt(thetaO, 30);
            GgxDistribution<double> ggx{a};
            BeckmannDistribution<double> beckmann{a};
            std::string where = " alpha " + std::to_string(a) + " theta_o " + std::to_string(thetaO);
            expectChiSquarePasses([&](Vec2<double> u) { return ggx.sampleVisibleNormal(wo, u); },
                                  [&](const Vec3<double>& h) { return ggx.visibleNormalPdf(wo, h); }, a,
                                  kPerConfiguration, "GGX VNDF" + where);
            expectChiSquarePasses([&](Vec2<double> u) { return beckmann.sampleVisibleNormal(wo, u); },
                                  [&](const Vec3<double>& h) { return beckmann.visibleNormalPdf(wo, h); }, a,
                                  kPerConfiguration, "Beckmann VNDF" + where);
        }
    }
}

// A sampled visible normal always faces wo, in float too, including at the extremes.
TEST(MicrofacetSampling, VisibleNormalsFaceTheViewerAtTheExtremes) {
    for (float a : {1e-4f, 0.01f, 1.0f}) {
        for (double thetaO : {0.0, 60.0, 89.9, 89.999}) {
            Vec3<float> wo = vecCast<float>(directionAt(thetaO, 77));
            for (std::uint64_t i = 0; i < 256; ++i) {
                CounterRng rng(3, i);
                Vec2<float> u = rng.uniform2<float>();
                for (Vec3<float> h : {GgxDistribution<float>{a}.sampleVisibleNormal(wo, u),
                                      BeckmannDistribution<float>{a}.sampleVisibleNormal(wo, u)}) {
                    ASSERT_TRUE(std::isfinite(h.x) && std::isfinite(h.y) && std::isfinite(h.z)) << a << " " << thetaO;
                    EXPECT_NEAR(length(h), 1.0f, 1e-6f);
                    EXPECT_GE(h.z, 0.0f);
                    EXPECT_GE(dot(wo, h), -1e-6f) << a << " " << thetaO << " " << h;
                }
            }
        }
    }
}

TEST(Microfacet, FiniteAndNonNegativeAtTheExtremes) {
    for (double a : {1e-4, 1.0}) {
        GgxDistribution<double> ggx{a};
        BeckmannDistribution<double> beckmann{a};
        for (double theta : {0.0, 1e-3, 45.0, 89.99, 90.0}) {
            Vec3<double> w = directionAt(theta, 13);
            for (double v : {ggx.D(w), beckmann.D(w), ggx.G1(w, Vec3<double>{0, 0, 1}), beckmann.G1(w, Vec3<double>{0, 0, 1})}) {
                EXPECT_TRUE(std::isfinite(v)) << a << " " << theta;
                EXPECT_GE(v, 0.0);
            }
            if (theta < 90) {
                EXPECT_GE(ggx.Lambda(w), 0.0);
                EXPECT_GE(beckmann.Lambda(w), 0.0);
                EXPECT_TRUE(std::isfinite(ggx.Lambda(w)) && std::isfinite(beckmann.Lambda(w)));
            }
        }
    }
}

}  // namespace
}  // namespace shadecheck
