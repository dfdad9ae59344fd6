#include "models/blinn_phong.h"

#include <gtest/gtest.h>

#include "models/test_support.h"

namespace shadecheck {
namespace {

using testing::albedo;
using testing::directionAt;

double halfAngleLobe(const Vec3<double>& wi, const Vec3<double>& wo, double ke) {
    Vec3<double> h = wi + wo;
    double cosThetaH = h.z / std::sqrt(h.x * h.x + h.y * h.y + h.z * h.z);
    return std::pow(cosThetaH, ke);
}

TEST(BlinnPhongLecture, IsTheLectureRadianceDividedByCosThetaI) {
    BlinnPhongLecture<double> m{Rgb<double>(0.6), 15.0};
    Vec3<double> wi = directionAt(50, 10), wo = directionAt(20, 200);
    EXPECT_NEAR(m.eval(wi, wo).r, 0.6 * halfAngleLobe(wi, wo, 15.0) / wi.z, 1e-15);
    EXPECT_NEAR(m.eval(wi, wo).r / m.eval(wo, wi).r, wo.z / wi.z, 1e-13);
}

TEST(BlinnPhong, ReciprocalFormIsSymmetric) {
    BlinnPhong<double> m{Rgb<double>(0.6), 15.0};
    Vec3<double> wi = directionAt(50, 10), wo = directionAt(20, 200);
    EXPECT_DOUBLE_EQ(m.eval(wi, wo).r, m.eval(wo, wi).r);
    EXPECT_NEAR(m.eval(wi, wo).r, 0.6 * halfAngleLobe(wi, wo, 15.0), 1e-15);
}

// shared/reference/brdf-data-and-values.md §5.2 (5 digits; tolerance as for Phong). The
// (ke+8)/(8π) normalization overshoots 1 at normal incidence: the model does not claim energy
// conservation.
TEST(BlinnPhongNormalized, AlbedoMatchesTabulatedValuesAndExceedsOne) {
    struct Row { double ke, theta, value; };
    for (Row r : {Row{1, 0, 1.02426}, Row{1, 30, 0.97796}, Row{1, 60, 0.83882}, Row{10, 0, 1.07478},
                  Row{10, 30, 0.86481}, Row{10, 60, 0.43026}, Row{10, 80, 0.18951}, Row{100, 0, 1.01810},
                  Row{100, 60, 0.26986}}) {
        BlinnPhongNormalized<double> m{Rgb<double>(1.0), r.ke};
        EXPECT_NEAR(albedo(m, directionAt(r.theta, 0), 0, 512, 1024), r.value, 2e-5)
            << "ke " << r.ke << " theta " << r.theta;
    }
    EXPECT_FALSE(BlinnPhongNormalized<double>::info().claims.energyConserving);
}

// The exact normalization's albedo is ks at normal incidence for every exponent (the closed
// form's derivation, checked by quadrature), and falls below it at oblique incidence; the
// real-time (ke+8)/(8π) one overshoots by the tabulated amount (ke = 10: 7.5 %).
TEST(BlinnPhongNormalizedExact, AlbedoIsKsAtNormalIncidenceAndBelowElsewhere) {
    for (double ke : {0.0, 1.0, 10.0, 100.0, 1000.0}) {
        BlinnPhongNormalizedExact<double> m = BlinnPhongNormalizedExact<double>::fromParameters(
            ParameterSet{}.set("ks", Rgb<double>(0.7)).set("ke", ke));
        EXPECT_NEAR(albedo(m, directionAt(0, 0), 0, 1024, 1024), 0.7, 2e-5 * 0.7) << "ke " << ke;
        // ke = 0 is Lambert (normalization 1/π), whose albedo is ks at every angle.
        for (double theta : {30.0, 60.0, 85.0}) {
            const double oblique = albedo(m, directionAt(theta, 0), 0, 512, 1024);
            if (ke == 0.0) EXPECT_NEAR(oblique, 0.7, 2e-5 * 0.7) << "theta " << theta;
            else EXPECT_LT(oblique, 0.7) << "ke " << ke << " theta " << theta;
        }
    }
    BlinnPhongNormalized<double> approximate{Rgb<double>(1.0), 10.0};
    BlinnPhongNormalizedExact<double> exact = BlinnPhongNormalizedExact<double>::fromParameters(
        ParameterSet{}.set("ks", Rgb<double>(1.0)).set("ke", 10.0));
    EXPECT_NEAR(approximate.eval(directionAt(0, 0), directionAt(0, 0)).r / exact.eval(directionAt(0, 0), directionAt(0, 0)).r,
                1.07478, 2e-5);
    EXPECT_TRUE(BlinnPhongNormalizedExact<double>::info().claims.energyConserving);
}

TEST(BlinnPhong, SampleAgreesWithEvalAndPdf) {
    testing::expectSampleAgreesWithEvalAndPdf(BlinnPhongLecture<double>{Rgb<double>(0.5), 20.0});
    testing::expectSampleAgreesWithEvalAndPdf(BlinnPhong<double>{Rgb<double>(0.5), 3.0});
    testing::expectSampleAgreesWithEvalAndPdf(BlinnPhongNormalized<double>{Rgb<double>(0.5), 500.0});
}

// ∫ pdf dωi is the probability that `sample` returns a direction (the rest of the lobe of h
// reflects below the horizon). Estimated from N = 2e5 calls, the fraction has a binomial standard
// error ≤ 0.5/sqrt(N) = 1.1e-3; the tolerance is 5 of them. At normal incidence the lost part is
// cos^(ke+1)(45°) = 2e-8: the integral is 1.
TEST(BlinnPhong, PdfIntegratesToTheSampledFraction) {
    BlinnPhong<double> m{Rgb<double>(0.5), 50.0};
    constexpr int kN = 200000;
    for (double theta : {0.0, 45.0, 80.0}) {
        Vec3<double> wo = directionAt(theta, 0);
        double integral = testing::integrateHemisphere([&](const Vec3<double>& wi) { return m.pdf(wi, wo); }, 512, 1024);
        int produced = 0;
        for (int i = 0; i < kN; ++i) {
            CounterRng rng(8, static_cast<std::uint64_t>(i));
            produced += m.sample(wo, rng.uniform2<double>(), 0.5).has_value();
        }
        EXPECT_LE(integral, 1.0 + 1e-9);
        EXPECT_NEAR(integral, double(produced) / kN, 5 * 0.5 / std::sqrt(double(kN))) << "theta " << theta;
        if (theta == 0.0) {
            EXPECT_NEAR(integral, 1.0, 1e-6);
        }
    }
}

// As for Phong: cos θH in float (a normalisation and a division) carries ≤ 4 ulps.
TEST(BlinnPhong, FloatAgreesWithLongDouble) {
    const double ke = 32.0;
    const double bound = 2.0 * (4.0 * ke + 2.0) * 1.1920929e-7;
    ParameterSet p = ParameterSet{}.set("ks", Rgb<double>(0.5)).set("ke", ke);
    EXPECT_LE(testing::maxFloatRelativeError<BlinnPhongLecture>(p), bound);
    EXPECT_LE(testing::maxFloatRelativeError<BlinnPhong>(p), bound);
    EXPECT_LE(testing::maxFloatRelativeError<BlinnPhongNormalized>(p), bound);
}

}  // namespace
}  // namespace shadecheck
