// Checks of the validators against closed forms and independent quadrature: what they measure
// on models whose answer is known.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "models/registry.h"
#include "models/test_support.h"
#include "validators/albedo.h"
#include "validators/stability.h"
#include "validators/suite.h"

namespace shadecheck {
namespace {

ValidationResult runNamed(const char* model, const char* preset, const char* validator) {
    const ModelEntry* entry = findModel(model);
    EXPECT_NE(entry, nullptr) << model;
    const Preset* p = entry->findPreset(preset);
    EXPECT_NE(p, nullptr) << preset;
    ValidationResult r = runCase({entry, p, findValidator(validator)}, Tier::Quick);
    std::cout << summaryLine(r) << "\n";
    return r;
}

double measure(const ValidationResult& r, const std::string& prefix) {
    for (const auto& m : r.measures)
        if (m.name.rfind(prefix, 0) == 0) return m.value;
    ADD_FAILURE() << "no measure " << prefix;
    return 0.0;
}

// The lecture's Phong divides by cosθi, so f(wi, wo)/f(wo, wi) = cosθo/cosθi exactly: the
// worst pair found must show exactly that ratio.
TEST(Validators, LecturePhongReciprocityFailsByTheCosineRatio) {
    ValidationResult r = runNamed("phong-lecture", "typical", "reciprocity");
    EXPECT_EQ(r.verdict, Verdict::ExpectedFailure);
    Rgb<double> forward = findModel("phong-lecture")->create(findModel("phong-lecture")->findPreset("typical")->values)
                              .eval(r.worst.wi, r.worst.wo);
    Rgb<double> backward = findModel("phong-lecture")->create(findModel("phong-lecture")->findPreset("typical")->values)
                               .eval(r.worst.wo, r.worst.wi);
    EXPECT_NEAR(forward.r / backward.r, r.worst.wo.z / r.worst.wi.z, 1e-9 * (r.worst.wo.z / r.worst.wi.z));
    EXPECT_GT(measure(r, "worst ratio"), 1e5);  // cosθ down to 1e-7 against ~1
}

// At ke = 1 the lecture lobe about the normal has albedo ks·2π/(ke+1) = 0.9π at normal
// incidence, its maximum: the energy validator must report that as an expected failure.
TEST(Validators, LecturePhongEnergyFailsByTheClosedFormAlbedo) {
    ValidationResult r = runNamed("phong-lecture", "broad", "energy");
    EXPECT_EQ(r.verdict, Verdict::ExpectedFailure);
    const Curve& albedo = r.curves.front();
    ASSERT_EQ(albedo.x.front(), 0.0);
    double halfWidth = albedo.upper.front() - albedo.y.front();
    EXPECT_NEAR(albedo.y.front(), 0.9 * kPi<double>, std::max(halfWidth, 1e-12));
    EXPECT_NEAR(r.figure, 0.9 * kPi<double>, 2 * std::max(halfWidth, 1e-12));
}

// The Monte Carlo albedo curve agrees with deterministic Gauss-Legendre quadrature of eval
// (an estimator that does not use the sampler), within the curve's own confidence band.
TEST(Validators, AlbedoCurveAgreesWithIndependentQuadrature) {
    const ModelEntry* entry = findModel("blinn-phong-normalized");
    ModelHandle h = entry->create(entry->findPreset("broad")->values);
    for (double theta : {0.0, 40.0, 80.0}) {
        Vec3<double> wo = testing::directionAt(theta, 0.0);
        double quadrature = testing::albedo(h, wo, 0, 512, 1024);
        AlbedoPoint p = estimateAlbedo(h, theta, 0.0, 12345, 200000);
        double mean = p.mean[0];
        double se = std::sqrt(std::max(0.0, p.sumSquares[0] / 200000.0 - mean * mean) / 200000.0);
        // 4.4σ: a two-sided normal bound at 1e-5, so three angles almost never fail by chance.
        EXPECT_NEAR(mean, quadrature, 4.4 * se + 1e-6) << "theta_o=" << theta;
    }
}

TEST(Validators, WhiteLambertAndPerfectMirrorPassTheFurnaceExactly) {
    for (auto [model, preset] : {std::pair{"lambert", "white"}, std::pair{"mirror", "perfect"}}) {
        ValidationResult r = runNamed(model, preset, "furnace");
        EXPECT_EQ(r.verdict, Verdict::Pass);
        for (double loss : r.curves.front().y) EXPECT_NEAR(loss, 0.0, 1e-9);
    }
    // A lossy preset reports its loss: Lambert kd = (0.8, 0.5, 0.3) loses 1 − 0.8 at least.
    ValidationResult typical = runNamed("lambert", "typical", "furnace");
    for (double loss : typical.curves.front().y) EXPECT_NEAR(loss, 0.2, 1e-9);
}

TEST(Validators, UlpDistances) {
    EXPECT_EQ(floatUlpError(1.0L, 1.0L), 0.0);
    EXPECT_DOUBLE_EQ(floatUlpError(1.0L + std::ldexp(1.0L, -23), 1.0L), 1.0);
    EXPECT_DOUBLE_EQ(floatUlpError(1.0L - std::ldexp(1.0L, -23), 1.0L), 1.0);  // spacing of the reference's binade
    EXPECT_DOUBLE_EQ(floatUlpError(3.0L * std::ldexp(1.0L, -149), std::ldexp(1.0L, -149)), 2.0);
    EXPECT_DOUBLE_EQ(doubleUlpError(1.0L + std::ldexp(1.0L, -50), 1.0L), 4.0);
    EXPECT_TRUE(std::isinf(floatUlpError(std::numeric_limits<long double>::quiet_NaN(), 1.0L)));
}

// Seeds come from the case's names, so a case gives the same figure alone, twice, on any thread
// count: the reproduce command is exact.
TEST(Validators, CasesAreDeterministic) {
    ValidationResult a = runNamed("phong-normalized", "typical", "sampling");
    ValidationResult b = runNamed("phong-normalized", "typical", "sampling");
    EXPECT_EQ(a.figure, b.figure);
    EXPECT_EQ(a.seed, caseSeed("sampling", "phong-normalized", "typical"));
    EXPECT_NE(caseSeed("sampling", "phong-normalized", "typical"), caseSeed("sampling", "phong-normalized", "sharp"));
    EXPECT_EQ(a.reproduce, reproduceCommand("phong-normalized", "typical", "sampling", a.seed, Tier::Quick));
}

// The threshold's text states the constant the verdict used (they are made from one value).
TEST(Validators, ThresholdTextsStateTheThresholdUsed) {
    for (const char* validator : {"reciprocity", "energy", "isotropy"}) {
        const ValidationResult r = runNamed("lambert", "typical", validator);
        std::ostringstream value;
        value << r.threshold;
        EXPECT_NE(r.thresholdText.find(value.str()), std::string::npos) << validator << ": " << r.thresholdText;
    }
}

TEST(Validators, AnisotropicClaimMustBeShown) {
    const ModelEntry* ward = findModel("ward");
    if (ward == nullptr || ward->info.claims.isotropic) GTEST_SKIP() << "no built-in model claims anisotropy";
    ValidationResult r = runNamed("ward", "typical", "isotropy");
    EXPECT_EQ(r.verdict, Verdict::Pass);
    EXPECT_GT(r.figure, 1e-3);
}

}  // namespace
}  // namespace shadecheck
