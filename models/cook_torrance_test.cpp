#include "models/cook_torrance.h"

#include <gtest/gtest.h>

#include "models/registry.h"
#include "models/test_support.h"

namespace shadecheck {
namespace {

using testing::directionAt;
using testing::integratePolarPanels;

constexpr double kHalfPi = M_PI / 2;

template <typename T>
using GgxCorrelatedSchlick = CookTorranceGgxSmithCorrelatedSchlick<T>;
template <typename T>
using GgxSeparableSchlick = CookTorranceGgxSmithSeparableSchlick<T>;

// F = 1 exactly: Schlick with f0 = 1.
template <template <typename> class D, typename G>
CookTorranceModel<double, D, G, SchlickFresnel> white(double alpha) {
    return {D<double>{alpha}, SchlickFresnel<double>{Rgb<double>(1.0)}};
}

// ∫ over h of g(wi(h), h), wi = reflect(wo, h), restricted to wi above the horizon, times the
// Jacobian 4 wo·h of h → wi (Walter 2007, eq. 14), i.e. ∫ g dωi over the upper hemisphere. For wo
// at (θo, φ = 0), wi.z = 2(wo·h) cosθh − cosθo > 0 ⇔ cosφh > −cotθo cot 2θh: the φ range is
// exact, θh ends at (90° + θo)/2 and the range starts to shrink at (90° − θo)/2 (a panel edge).
template <typename G>
double integrateOverReflectedDirections(G&& g, double thetaODegrees, double width, int thetaNodes = 24,
                                        int phiNodes = 48) {
    double thetaO = thetaODegrees * M_PI / 180;
    Vec3<double> wo = directionAt(thetaODegrees, 0);
    auto phiMax = [&](double thetaH) {
        double numerator = -std::cos(thetaO) * std::cos(2 * thetaH);
        double denominator = std::sin(thetaO) * std::sin(2 * thetaH);
        if (denominator == 0) return numerator < 0 ? M_PI : 0.0;
        return std::acos(std::clamp(numerator / denominator, -1.0, 1.0));
    };
    return integratePolarPanels(
        [&](const Vec3<double>& h) {
            Vec3<double> wi = reflect(wo, h);
            if (!(wi.z > 0)) return 0.0;
            return g(wi, wo) * 4 * dot(wo, h);
        },
        width, {(kHalfPi - thetaO) / 2, (kHalfPi + thetaO) / 2}, phiMax, thetaNodes, phiNodes);
}

template <typename Model>
double albedoOverH(const Model& m, double thetaODegrees, double alpha, int thetaNodes = 24, int phiNodes = 48) {
    return integrateOverReflectedDirections(
        [&](const Vec3<double>& wi, const Vec3<double>& wo) { return m.eval(wi, wo).r * wi.z; }, thetaODegrees,
        alpha / 4, thetaNodes, phiNodes);
}

double degreesOfCosine(double mu) { return std::acos(mu) * 180 / M_PI; }

// shared/reference/brdf-data-and-values.md §5.4: E(μ, α), GGX, F = 1, height-correlated Smith.
// The table prints 5 decimals (rounding ≤ 5e-6) from its author's own quadrature, which §5.4
// says reproduces Cycles' table to 1e-6: tolerance 5e-6 + 1e-6. Our quadrature (24×48 nodes per
// panel) is converged to ~1e-15 (12×24 nodes already agree to 1e-9, checked below). The entries
// at μ = 1, α = 0.05 and 0.1 sit 5.9e-6 from ours; a 30-digit adaptive 1-D integral (mpmath,
// E(1) = 2π∫ D(θ) cosθ sinθ/(1 + Λ(2θ)) dθ) gives 0.9972958685 and 0.9883040565, agreeing with
// ours to 1e-15, so it is the table that is ~1e-6 off there, as its error budget allows.
TEST(CookTorranceGgx, AlbedoMatchesTheTabulatedSingleScatteringAlbedo) {
    constexpr double kTolerance = 5e-6 + 1e-6;
    const double mus[] = {1.0, 0.75, 0.5, 0.25, 0.1};
    struct Row { double alpha; double e[5]; };
    const Row rows[] = {{0.05, {0.99729, 0.99614, 0.99272, 0.97451, 0.91135}},
                        {0.10, {0.98831, 0.98314, 0.96920, 0.92162, 0.88345}},
                        {0.25, {0.91581, 0.89153, 0.85726, 0.84008, 0.89162}},
                        {0.50, {0.68785, 0.68208, 0.69825, 0.76520, 0.86011}},
                        {0.75, {0.46392, 0.50141, 0.56462, 0.68025, 0.81071}},
                        {1.00, {0.30685, 0.36453, 0.45069, 0.59764, 0.76021}}};
    for (const Row& row : rows) {
        auto m = white<GgxDistribution, SmithCorrelatedMasking>(row.alpha);
        for (int j = 0; j < 5; ++j) {
            double theta = degreesOfCosine(mus[j]);
            double e = albedoOverH(m, theta, row.alpha);
            EXPECT_NEAR(e, row.e[j], kTolerance) << "alpha " << row.alpha << " mu " << mus[j];
            EXPECT_NEAR(e, albedoOverH(m, theta, row.alpha, 12, 24), 1e-8) << "quadrature not converged";
        }
    }
}

// The same reference's independent check, Blender Cycles' table_ggx_E (row j ↔ μ = j/31,
// column i ↔ α = (i/31)²), printed with 6 decimals: tolerance 5e-7 for the rounding plus the
// 1e-6 to which §5.4 says the reference's integration reproduces it.
TEST(CookTorranceGgx, AlbedoMatchesCyclesTable) {
    struct Entry { int j, i; double value; };
    for (Entry e : {Entry{31, 31, 0.306853}, Entry{31, 16, 0.903873}, Entry{15, 31, 0.457779}, Entry{3, 31, 0.765057}}) {
        double alpha = std::pow(e.i / 31.0, 2);
        auto m = white<GgxDistribution, SmithCorrelatedMasking>(alpha);
        EXPECT_NEAR(albedoOverH(m, degreesOfCosine(e.j / 31.0), alpha), e.value, 5e-7 + 1e-6) << e.j << " " << e.i;
    }
}

// §5.4: separable G1·G1 equals the correlated form at μ = 1 (one direction is the normal, Λ = 0)
// and loses more at grazing: 0.55791 (α = 1) and 0.77228 (α = 0.5) at μ = 0.1. Tolerance as above.
TEST(CookTorranceGgx, SeparableMaskingLosesMoreAtGrazing) {
    constexpr double kTolerance = 5e-6 + 1e-6;
    auto separable1 = white<GgxDistribution, SmithSeparableMasking>(1.0);
    auto separableHalf = white<GgxDistribution, SmithSeparableMasking>(0.5);
    double grazing = degreesOfCosine(0.1);
    EXPECT_NEAR(albedoOverH(separable1, grazing, 1.0), 0.55791, kTolerance);
    EXPECT_NEAR(albedoOverH(separableHalf, grazing, 0.5), 0.77228, kTolerance);
    EXPECT_NEAR(albedoOverH(separable1, 0.0, 1.0), 0.30685, kTolerance);
    EXPECT_NEAR(albedoOverH(separableHalf, 0.0, 0.5), 0.68785, kTolerance);
}

// Single scattering never gains energy: with F = 1 the albedo is at most 1 for every D and G
// (the V-cavity term satisfies the projected-area normalisation too, see microfacet_test), and
// the rough surfaces lose a visible amount. Quadrature error < 1e-6 (as above, the V-cavity's
// min() kink costs more, so 1e-5).
template <template <typename> class D, typename G>
void expectSingleScatteringLosesEnergy(const char* what) {
    for (double alpha : {0.05, 0.3, 1.0}) {
        for (double theta : {0.0, 45.0, 80.0, 89.0}) {
            double e = albedoOverH(white<D, G>(alpha), theta, alpha);
            EXPECT_LE(e, 1.0 + 1e-5) << what << " alpha " << alpha << " theta " << theta;
            EXPECT_GT(e, 0.0);
            if (alpha == 1.0 && theta == 0.0) {
                EXPECT_LT(e, 0.5) << what << ": half the normals reflect below the horizon";
            }
        }
    }
}

TEST(CookTorrance, SingleScatteringLosesEnergy) {
    expectSingleScatteringLosesEnergy<BeckmannDistribution, VCavityMasking>("Beckmann V-cavity");
    expectSingleScatteringLosesEnergy<BeckmannDistribution, SmithSeparableMasking>("Beckmann separable");
    expectSingleScatteringLosesEnergy<BeckmannDistribution, SmithCorrelatedMasking>("Beckmann correlated");
    expectSingleScatteringLosesEnergy<GgxDistribution, VCavityMasking>("GGX V-cavity");
    expectSingleScatteringLosesEnergy<GgxDistribution, SmithSeparableMasking>("GGX separable");
    expectSingleScatteringLosesEnergy<GgxDistribution, SmithCorrelatedMasking>("GGX correlated");
}

// The formula written out once more from the papers, in their tan θ notation: Walter 2007 eqs.
// 25, 27 (exact), 33, 34; the V-cavity G of Cook & Torrance 1982.
TEST(CookTorrance, EvalIsTheMicrofacetFormula) {
    const double alpha = 0.35, eta = 1.7;
    Vec3<double> wi = directionAt(55, 20), wo = directionAt(35, 170);
    Vec3<double> h = halfVector(wi, wo);
    double tanH2 = std::pow(std::tan(std::acos(h.z)), 2), cos4 = std::pow(h.z, 4), a2 = alpha * alpha;
    double dGgx = a2 / (M_PI * cos4 * sqr(a2 + tanH2));
    double dBeckmann = std::exp(-tanH2 / a2) / (M_PI * a2 * cos4);
    auto tanOf = [](const Vec3<double>& w) { return std::tan(std::acos(w.z)); };
    auto g1Ggx = [&](const Vec3<double>& w) { return 2 / (1 + std::sqrt(1 + a2 * sqr(tanOf(w)))); };
    auto lambdaBeckmann = [&](const Vec3<double>& w) {
        double a = 1 / (alpha * tanOf(w));
        return 0.5 * (std::erf(a) - 1) + std::exp(-a * a) / (2 * a * std::sqrt(M_PI));
    };
    double gVCavity = std::min({1.0, 2 * h.z * wo.z / dot(wo, h), 2 * h.z * wi.z / dot(wi, h)});
    double f = fresnelDielectric(dot(wi, h), eta);
    double denominator = 4 * wi.z * wo.z;
    auto expectModel = [&](auto model, double expected, const char* what) {
        EXPECT_NEAR(model.eval(wi, wo).r, expected, 1e-13 * expected) << what;
        EXPECT_NEAR(model.eval(wi, wo).b, expected, 1e-13 * expected) << what;
    };
    expectModel(CookTorranceGgxVCavityDielectric<double>{{alpha}, {eta}}, dGgx * gVCavity * f / denominator, "GGX V");
    expectModel(CookTorranceGgxSmithSeparableDielectric<double>{{alpha}, {eta}}, dGgx * g1Ggx(wi) * g1Ggx(wo) * f / denominator, "GGX sep");
    expectModel(CookTorranceGgxSmithCorrelatedDielectric<double>{{alpha}, {eta}},
                dGgx / (1 / g1Ggx(wi) + 1 / g1Ggx(wo) - 1) * f / denominator, "GGX corr");
    expectModel(CookTorranceBeckmannVCavityDielectric<double>{{alpha}, {eta}}, dBeckmann * gVCavity * f / denominator, "Beckmann V");
    expectModel(CookTorranceBeckmannSmithSeparableDielectric<double>{{alpha}, {eta}},
                dBeckmann / ((1 + lambdaBeckmann(wi)) * (1 + lambdaBeckmann(wo))) * f / denominator, "Beckmann sep");
    expectModel(CookTorranceBeckmannSmithCorrelatedDielectric<double>{{alpha}, {eta}},
                dBeckmann / (1 + lambdaBeckmann(wi) + lambdaBeckmann(wo)) * f / denominator, "Beckmann corr");
    CookTorranceGgxVCavityDielectric<double> model{{alpha}, {eta}};
    EXPECT_EQ(model.eval(directionAt(95, 0), wo).r, 0.0);
    EXPECT_EQ(model.eval(wi, directionAt(95, 0)).r, 0.0);
}

// F belongs at the microfacet angle wi·h. Here wi·h = cos 70° while cosθi = cos 80° and
// cosθo = cos 60°, and the three Fresnel values differ by far more than rounding; the ratio to
// the F = 1 model is F itself.
TEST(CookTorrance, FresnelIsEvaluatedAtTheMicrofacetAngle) {
    Vec3<double> wi = directionAt(80, 0), wo = directionAt(60, 180);
    double cosThetaD = dot(wi, halfVector(wi, wo));
    ASSERT_NEAR(cosThetaD, std::cos(70 * M_PI / 180), 1e-15);
    auto reference = white<GgxDistribution, SmithCorrelatedMasking>(0.4).eval(wi, wo).r;
    const ConductorRgb gold = *findConductor("gold");
    CookTorranceGgxSmithCorrelatedDielectric<double> dielectric{{0.4}, {1.5}};
    CookTorranceGgxSmithCorrelatedConductor<double> conductor{{0.4}, {gold.n, gold.k}};
    CookTorranceGgxSmithCorrelatedSchlick<double> schlick{{0.4}, {Rgb<double>(0.04)}};
    for (double wrongCosine : {wi.z, wo.z}) {
        EXPECT_GT(std::abs(fresnelDielectric(cosThetaD, 1.5) - fresnelDielectric(wrongCosine, 1.5)), 0.02);
        EXPECT_GT(std::abs(fresnelConductor(cosThetaD, gold.n.b, gold.k.b) - fresnelConductor(wrongCosine, gold.n.b, gold.k.b)), 0.02);
        EXPECT_GT(std::abs(fresnelSchlick(cosThetaD, 0.04) - fresnelSchlick(wrongCosine, 0.04)), 0.02);
    }
    EXPECT_NEAR(dielectric.eval(wi, wo).r / reference, fresnelDielectric(cosThetaD, 1.5), 1e-14);
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(conductor.eval(wi, wo)[c] / reference, fresnelConductor(cosThetaD, gold.n[c], gold.k[c]), 1e-14);
        EXPECT_NEAR(schlick.eval(wi, wo)[c] / reference, fresnelSchlick(cosThetaD, 0.04), 1e-14);
    }
}

std::vector<const ModelEntry*> microfacetEntries() {
    std::vector<const ModelEntry*> entries;
    for (const auto& m : builtinModels())
        if (m.info.name.rfind("cook-torrance-", 0) == 0 || m.info.name == "blinn") entries.push_back(&m);
    return entries;
}

// The 2 × 3 × 3 combinations of D, G and F, and GGX smith-correlated with Schlick at the
// transmitted cosine (the trade's Fresnel-inside-glass variant).
TEST(CookTorrance, AllEighteenCombinationsAndTheDielectricSchlickAreRegistered) {
    int cookTorrance = 0;
    for (const ModelEntry* m : microfacetEntries()) {
        EXPECT_TRUE(m->info.claims.reciprocal && m->info.claims.energyConserving && m->info.claims.isotropic);
        if (m->info.name == "blinn" || m->info.name == "cook-torrance-ggx-kulla-conty") continue;
        ++cookTorrance;
        // Single scattering: nothing is lossless.
        for (const auto& p : m->presets) EXPECT_FALSE(p.lossless) << m->info.name << "/" << p.name;
    }
    EXPECT_EQ(cookTorrance, 19);
    const ModelEntry* dielectricSchlick = findModel("cook-torrance-ggx-smith-correlated-schlick-dielectric");
    ASSERT_NE(dielectricSchlick, nullptr);
    EXPECT_NE(dielectricSchlick->findPreset("inside-glass"), nullptr);
    EXPECT_NE(findModel("cook-torrance-ggx-smith-correlated-schlick"), nullptr);
    EXPECT_NE(findModel("cook-torrance-beckmann-v-cavity-dielectric"), nullptr);
    ASSERT_NE(findModel("cook-torrance-ggx-smith-correlated-schlick")->findPreset("white"), nullptr);
}

TEST(CookTorrance, SampleAgreesWithEvalAndPdf) {
    for (const ModelEntry* m : microfacetEntries())
        for (const char* preset : {"typical", "smooth", "rough", "sharp", "broad"})
            if (const Preset* p = m->findPreset(preset)) {
                SCOPED_TRACE(m->info.name + "/" + preset);
                testing::expectSampleAgreesWithEvalAndPdf(m->create(p->values));
            }
}

TEST(CookTorrance, IsReciprocal) {
    for (const ModelEntry* m : microfacetEntries()) {
        ModelHandle h = m->create(m->presets.front().values);
        for (const auto& wo : testing::fixedOutgoingDirections())
            for (const auto& wi : testing::fixedOutgoingDirections()) {
                Rgb<double> a = h.eval(wi, wo), b = h.eval(wo, wi);
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1e-13 * std::abs(a[c])) << m->info.name;
            }
    }
}

// At the ends of the ranges (alpha = 1e-4, the range-end presets of every Fresnel parameter) and
// at grazing angles, eval, pdf and samples stay finite and non-negative.
TEST(CookTorrance, FiniteAndNonNegativeAtTheExtremes) {
    std::vector<Vec3<double>> directions = {directionAt(0, 0), directionAt(1e-4, 30), directionAt(60, 100),
                                            directionAt(89.99, 200), directionAt(89.9999, 280)};
    for (const ModelEntry* m : microfacetEntries()) {
        for (const auto& preset : m->presets) {
            ModelHandle h = m->create(preset.values);
            SCOPED_TRACE(m->info.name + "/" + preset.name);
            for (const auto& wo : directions) {
                for (const auto& wi : directions) {
                    Rgb<double> f = h.eval(wi, wo);
                    for (int c = 0; c < 3; ++c) ASSERT_TRUE(std::isfinite(f[c]) && f[c] >= 0) << wi << " " << wo;
                    double pdf = h.pdf(wi, wo);
                    ASSERT_TRUE(std::isfinite(pdf) && pdf >= 0) << wi << " " << wo;
                }
                Vec3<double> mirror = reflectAboutNormal(wo);
                Rgb<double> peak = h.eval(mirror, wo);
                ASSERT_TRUE(std::isfinite(peak.r) && peak.r >= 0) << wo;
                for (std::uint64_t i = 0; i < 16; ++i) {
                    CounterRng rng(11, i);
                    auto s = h.sample(wo, rng.uniform2<double>(), 0.5);
                    if (!s) continue;
                    ASSERT_TRUE(std::isfinite(s->pdf) && s->pdf > 0 && std::isfinite(s->weight.r) && s->weight.r >= 0) << wo;
                }
            }
        }
    }
}

// Back-scattering at grazing (wi ≈ −wo, both just above the horizon, so h ≈ n and wi·h ≪ 1) is
// where a microfacet cosine computed as a dot product with h loses all its digits. Computed as
// |wi + wo|/2 it is symmetric in wi, wo and unchanged by a rotation about the normal: the values
// agree to rounding (1e-9 leaves 1e4 ulps for the rotated inputs' own rounding).
TEST(CookTorrance, GrazingBackscatterIsReciprocalAndIsotropic) {
    auto rotate = [](const Vec3<double>& w, double a) {
        return Vec3<double>{std::cos(a) * w.x - std::sin(a) * w.y, std::sin(a) * w.x + std::cos(a) * w.y, w.z};
    };
    auto grazing = [](double x, double y, double z) { double s = std::sqrt(1 - z * z); return Vec3<double>{s * x, s * y, z}; };
    Vec3<double> wi = grazing(0.955336, 0.29552, 1e-5), wo = grazing(-0.955336, -0.29552, 1e-7);
    for (const ModelEntry* m : microfacetEntries()) {
        for (const char* preset : {"typical", "smooth"}) {
            const Preset* p = m->findPreset(preset);
            if (!p) continue;
            ModelHandle h = m->create(p->values);
            double f = h.eval(wi, wo).r;
            ASSERT_GT(f, 0.0) << m->info.name;
            EXPECT_EQ(f, h.eval(wo, wi).r) << m->info.name;
            for (double a : {0.7, 2.59706}) {
                EXPECT_NEAR(h.eval(rotate(wi, a), rotate(wo, a)).r, f, 1e-9 * f) << m->info.name << "/" << preset;
            }
        }
    }
}

// ∫ pdf dωi is the probability that `sample` returns a direction (visible normals whose
// reflection stays above the horizon). From N = 1e5 calls the fraction has a binomial standard
// error ≤ 0.5/sqrt(N) = 1.6e-3; the tolerance is 5 of them. The integral itself never exceeds 1.
template <typename Model>
void expectPdfIntegratesToSampledFraction(const Model& m, double alpha, const char* what) {
    constexpr int kN = 100000;
    for (double theta : {0.0, 45.0, 80.0}) {
        Vec3<double> wo = directionAt(theta, 0);
        double integral = integrateOverReflectedDirections(
            [&](const Vec3<double>& wi, const Vec3<double>& w) { return m.pdf(wi, w); }, theta, alpha / 4);
        int produced = 0;
        for (int i = 0; i < kN; ++i) {
            CounterRng rng(9, static_cast<std::uint64_t>(i));
            produced += m.sample(wo, rng.uniform2<double>(), 0.5).has_value();
        }
        EXPECT_LE(integral, 1.0 + 1e-6) << what;
        EXPECT_NEAR(integral, double(produced) / kN, 5 * 0.5 / std::sqrt(double(kN))) << what << " theta " << theta;
    }
}

TEST(CookTorrance, PdfIntegratesToTheSampledFraction) {
    expectPdfIntegratesToSampledFraction(CookTorranceGgxSmithCorrelatedSchlick<double>{{0.5}, {}}, 0.5, "GGX 0.5");
    expectPdfIntegratesToSampledFraction(CookTorranceGgxVCavityConductor<double>{{1.0}, {}}, 1.0, "GGX 1");
    expectPdfIntegratesToSampledFraction(CookTorranceBeckmannSmithSeparableDielectric<double>{{0.5}, {}}, 0.5, "Beckmann 0.5");
    expectPdfIntegratesToSampledFraction(CookTorranceBeckmannSmithCorrelatedSchlick<double>{{1.0}, {}}, 1.0, "Beckmann 1");
}

// float against long double on typical inputs (exact in float, θ ≤ 84°), at alpha = 0.3.
// Error budget, in units of float's ε = 1.19e-7: the half vector (sum, length, division) carries
// ≤ 3ε per component; GGX's D ∝ (x² + y² + α²z²)^−2 doubles the ~7ε of its base, ≤ 16ε; Beckmann's
// exp(−tan²θh/α²) turns the ~8ε relative error of tan² into an absolute one of 8ε·tan²θh/α² in the
// exponent, and above the 1e-3-of-peak floor tan²θh/α² ≤ ln(1e3) + 4 ≈ 11, ≤ 90ε; Λ and G ≤ 8ε;
// the Fresnel terms amplify their cosine's 4ε by their condition number ≤ 4 near θd = 84°, ≤ 16ε;
// the final products ≤ 6ε. Sum for Beckmann: ≤ 120ε = 1.4e-5.
template <template <typename> class M>
double floatError() {
    return testing::maxFloatRelativeError<M>(ParameterSet::defaults(M<double>::schema()));
}

TEST(CookTorrance, FloatAgreesWithLongDouble) {
    constexpr double kBound = 120 * 1.1920929e-7;
    const double errors[] = {
        floatError<CookTorranceBeckmannVCavityDielectric>(),
        floatError<CookTorranceBeckmannVCavityConductor>(),
        floatError<CookTorranceBeckmannVCavitySchlick>(),
        floatError<CookTorranceBeckmannSmithSeparableDielectric>(),
        floatError<CookTorranceBeckmannSmithSeparableConductor>(),
        floatError<CookTorranceBeckmannSmithSeparableSchlick>(),
        floatError<CookTorranceBeckmannSmithCorrelatedDielectric>(),
        floatError<CookTorranceBeckmannSmithCorrelatedConductor>(),
        floatError<CookTorranceBeckmannSmithCorrelatedSchlick>(),
        floatError<CookTorranceGgxVCavityDielectric>(),
        floatError<CookTorranceGgxVCavityConductor>(),
        floatError<CookTorranceGgxVCavitySchlick>(),
        floatError<CookTorranceGgxSmithSeparableDielectric>(),
        floatError<CookTorranceGgxSmithSeparableConductor>(),
        floatError<CookTorranceGgxSmithSeparableSchlick>(),
        floatError<CookTorranceGgxSmithCorrelatedDielectric>(),
        floatError<CookTorranceGgxSmithCorrelatedConductor>(),
        floatError<CookTorranceGgxSmithCorrelatedSchlick>(),
    };
    for (double e : errors) EXPECT_LE(e, kBound);
}

}  // namespace
}  // namespace shadecheck
