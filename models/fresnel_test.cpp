#include "models/fresnel.h"

#include <gtest/gtest.h>

#include "models/conductors.h"

namespace shadecheck {
namespace {

double degrees(double d) { return std::cos(d * M_PI / 180.0); }

TEST(FresnelDielectric, NormalIncidenceBrewsterAndTotalInternalReflection) {
    EXPECT_NEAR(fresnelDielectric(1.0, 1.5), 0.04, 1e-15);
    EXPECT_NEAR(fresnelDielectric(1.0, 1.0), 0.0, 1e-15);
    // At Brewster's angle tanθ = η the parallel reflectance vanishes; the unpolarised value is
    // half the perpendicular one, Rs = ((cosθi − η cosθt)/(cosθi + η cosθt))².
    double eta = 1.5, thetaB = std::atan(eta);
    double ci = std::cos(thetaB), ct = std::sqrt(1 - std::sin(thetaB) * std::sin(thetaB) / (eta * eta));
    double rs = std::pow((ci - eta * ct) / (ci + eta * ct), 2);
    EXPECT_NEAR(fresnelDielectric(ci, eta), 0.5 * rs, 1e-15);
    // From inside glass beyond the critical angle asin(1/1.5) = 41.8°: total internal reflection.
    EXPECT_EQ(fresnelDielectric(-degrees(45.0), 1.5), 1.0);
    EXPECT_LT(fresnelDielectric(-degrees(40.0), 1.5), 1.0);
    EXPECT_NEAR(fresnelDielectric(1e-9, 1.5), 1.0, 1e-8) << "grazing incidence reflects everything";
}

TEST(FresnelConductor, NormalIncidenceMatchesClosedForm) {
    for (const auto& m : kConductorsSpectral) {
        double n = m.ior.n, k = m.ior.k;
        EXPECT_NEAR(fresnelConductor(1.0, n, k), ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k), 1e-14)
            << m.name;
        EXPECT_NEAR(fresnelConductor(1.0, n, k), conductorF0(n, k), 1e-14);
    }
}

TEST(FresnelConductor, ReducesToDielectricWhenKIsZero) {
    for (double theta : {0.0, 20.0, 45.0, 70.0, 89.0})
        EXPECT_NEAR(fresnelConductor(degrees(theta), 1.745, 0.0), fresnelDielectric(degrees(theta), 1.745), 1e-14)
            << theta;
}

// Table values of shared/reference/brdf-data-and-values.md §3.2. The table prints F to 3 digits
// (±5e-4) from n, k that it prints to 3-4 digits; propagating that input rounding (±5e-4 in n,
// ±5e-3 in k) through F adds up to ±1.7e-4 for Al at 0.5 µm. Tolerance: 5e-4 + 1.7e-4.
constexpr double kTableTolerance = 6.7e-4;

TEST(FresnelConductor, AluminiumReflectanceVariesWithWavelength) {
    EXPECT_NEAR(fresnelConductor(degrees(0), 0.813, 6.05), 0.919, kTableTolerance);
    EXPECT_NEAR(fresnelConductor(degrees(60), 0.813, 6.05), 0.905, kTableTolerance);
    EXPECT_NEAR(fresnelConductor(degrees(80), 0.813, 6.05), 0.873, kTableTolerance);
    EXPECT_NEAR(fresnelConductor(degrees(0), 2.35, 20.31), 0.978, kTableTolerance);
    EXPECT_NEAR(fresnelConductor(degrees(60), 2.35, 20.31), 0.973, kTableTolerance);
    EXPECT_NEAR(fresnelConductor(degrees(80), 2.35, 20.31), 0.941, kTableTolerance);
    EXPECT_NEAR(fresnelConductor(degrees(0), 1.745, 0.0), 0.074, kTableTolerance) << "MgO";
    EXPECT_NEAR(fresnelConductor(degrees(80), 1.745, 0.0), 0.415, kTableTolerance) << "MgO";
    EXPECT_NEAR(fresnelConductor(1e-12, 0.813, 6.05), 1.0, 1e-9);
}

TEST(FresnelConductor, RgbF0OfCommonMetals) {
    auto gold = findConductor("gold");
    ASSERT_TRUE(gold);
    Rgb<double> f0 = fresnelConductor(1.0, gold->n, gold->k);
    EXPECT_NEAR(f0.r, 0.944, 5e-4);
    EXPECT_NEAR(f0.g, 0.776, 5e-4);
    EXPECT_NEAR(f0.b, 0.373, 5e-4);
    auto copper = findConductor("copper");
    ASSERT_TRUE(copper);
    EXPECT_NEAR(fresnelConductor(1.0, copper->n, copper->k).g, 0.721, 5e-4);
    EXPECT_FALSE(findConductor("unobtainium"));
}

TEST(FresnelSchlick, EndpointsAndTheKnownErrorForAluminium) {
    EXPECT_DOUBLE_EQ(fresnelSchlick(1.0, 0.04), 0.04);
    EXPECT_DOUBLE_EQ(fresnelSchlick(0.0, 0.04), 1.0);
    EXPECT_DOUBLE_EQ(fresnelSchlick(0.5, 0.2), 0.2 + 0.8 / 32.0);
    // Schlick misses the conductor's grazing dip: for Al at 500 nm (Palik n 0.769, k 6.08) the
    // reference gives +0.078 at 83°.
    double n = 0.769, k = 6.08, f0 = conductorF0(n, k);
    double c = degrees(83.0);
    EXPECT_NEAR(fresnelSchlick(c, f0) - fresnelConductor(c, n, k), 0.078, 2e-3);
}

// From outside (eta > 1) the dielectric form is Schlick at cosθi. From inside glass (eta = 1/1.5)
// it is 1 beyond the critical angle asin(1/1.5) = 41.81°, as the exact dielectric Fresnel, while
// the naive form stays near f0 there; below it, it follows the exact curve to within Schlick's
// own error outside (the swap symmetry of Fresnel's equations, see fresnel.h).
TEST(FresnelSchlickDielectric, OutsideIsSchlickAndInsideFollowsTheCriticalAngle) {
    const double f0 = 0.04;
    for (double c : {0.0, 0.3, 0.7, 1.0}) EXPECT_DOUBLE_EQ(fresnelSchlickDielectric(c, 1.5, f0), fresnelSchlick(c, f0));
    const double eta = 1.0 / 1.5, critical = std::asin(eta);
    EXPECT_EQ(fresnelSchlickDielectric(std::cos(critical + 1e-6), eta, f0), 1.0);
    EXPECT_EQ(fresnelDielectric(std::cos(critical + 1e-6), eta), 1.0);
    EXPECT_LT(fresnelSchlick(std::cos(critical + 1e-6), f0), 0.06) << "the naive form misses total internal reflection";
    double insideError = 0.0, outsideError = 0.0;
    for (double theta = 0.0; theta < critical; theta += 1e-4) {
        const double cosThetaT = std::sqrt(1.0 - std::sin(theta) * std::sin(theta) / (eta * eta));
        insideError = std::max(insideError, std::abs(fresnelSchlickDielectric(std::cos(theta), eta, f0) -
                                                     fresnelDielectric(std::cos(theta), eta)));
        outsideError = std::max(outsideError, std::abs(fresnelSchlick(cosThetaT, f0) - fresnelDielectric(cosThetaT, 1.5)));
    }
    EXPECT_NEAR(insideError, outsideError, 1e-3) << "inside, Schlick errs as it does at the matching outside angle";
    EXPECT_LT(insideError, 0.05);
}

}  // namespace
}  // namespace shadecheck
