// The false-alarm rate of the statistical validators on correct models: over 100 seeds, the
// chi-square sampling test must reject about as often as its significance level says, and its
// p-values must look uniform. Too many rejections means the expected counts are wrong (a biased
// quadrature, a pooling error); too few means the test is weaker than it claims.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "models/registry.h"
#include "validators/directions.h"
#include "validators/sampling.h"
#include "validators/statistics.h"

namespace shadecheck {
namespace {

constexpr int kSeeds = 100;
// Family-wise level of the bounds on the rejection counts below: a correct implementation
// lands outside them with probability below 0.1% per bound.
constexpr double kBoundLevel = 0.001;

struct Rate {
    int rejectedAt001 = 0;
    int rejectedAt01 = 0;
    double kolmogorovSmirnov = 0.0;
};

Rate measure(const char* model, const Vec3<double>& wo, DeclaredPrecision precision = DeclaredPrecision::Float64) {
    const ModelEntry* entry = findModel(model);
    EXPECT_NE(entry, nullptr);
    ModelHandle handle = entry->create(entry->findPreset("typical")->values).judgedAt(precision);
    std::vector<double> p;
    for (int s = 0; s < kSeeds; ++s)
        p.push_back(samplingPValue(handle, wo, hashCombine(hashString("false-alarm"), s), 100000, 80));
    Rate r;
    for (double v : p) {
        r.rejectedAt001 += v < 0.01;
        r.rejectedAt01 += v < 0.1;
    }
    std::sort(p.begin(), p.end());
    for (int i = 0; i < kSeeds; ++i)
        r.kolmogorovSmirnov = std::max({r.kolmogorovSmirnov, std::abs(p[i] - double(i) / kSeeds),
                                        std::abs(p[i] - double(i + 1) / kSeeds)});
    std::cout << model << " (" << toString(precision) << "): rejections at 0.01: " << r.rejectedAt001 << "/" << kSeeds
              << ", at 0.1: " << r.rejectedAt01 << "/" << kSeeds << ", KS distance " << r.kolmogorovSmirnov << "\n";
    return r;
}

void expectCalibrated(const Rate& r) {
    EXPECT_LE(r.rejectedAt001, binomialUpperCount(kSeeds, 0.01, kBoundLevel));
    EXPECT_LE(r.rejectedAt01, binomialUpperCount(kSeeds, 0.1, kBoundLevel));
    EXPECT_GE(r.rejectedAt01, binomialLowerCount(kSeeds, 0.1, kBoundLevel));
    // Kolmogorov-Smirnov critical distance at level 0.001 for n = 100: 1.95/√n (asymptotic).
    EXPECT_LE(r.kolmogorovSmirnov, 1.95 / std::sqrt(double(kSeeds)));
}

TEST(FalseAlarm, ChiSquareOnLambertIsCalibrated) { expectCalibrated(measure("lambert", directionAtDegrees(37, 20))); }

TEST(FalseAlarm, ChiSquareOnNormalizedPhongAtGrazingIsCalibrated) {
    expectCalibrated(measure("phong-normalized", directionFromCosine(0.01, 1.1)));
}

// The float instantiations (issue 15): sampling in float must not make a correct model reject
// more often than the level says.
TEST(FalseAlarm, ChiSquareOnFloat32LambertIsCalibrated) {
    expectCalibrated(measure("lambert", directionAtDegrees(37, 20), DeclaredPrecision::Float32));
}

TEST(FalseAlarm, ChiSquareOnFloat32GgxSchlickIsCalibrated) {
    expectCalibrated(measure("cook-torrance-ggx-smith-correlated-schlick", directionAtDegrees(37, 20),
                             DeclaredPrecision::Float32));
}

TEST(FalseAlarm, ChiSquareOnFloat32NormalizedPhongAtGrazingIsCalibrated) {
    expectCalibrated(measure("phong-normalized", directionFromCosine(0.01, 1.1), DeclaredPrecision::Float32));
}

// In binary16 the chi-square carries the sampler's and the pdf's rounding as variance of the
// expected counts (validators/sampling.h), which makes it conservative by construction: it must
// still reject no more often than its level, but is not expected to reach it (the lower bound
// and the uniformity of the p-values are not asserted).
void expectNoMoreThanTheLevel(const Rate& r) {
    EXPECT_LE(r.rejectedAt001, binomialUpperCount(kSeeds, 0.01, kBoundLevel));
    EXPECT_LE(r.rejectedAt01, binomialUpperCount(kSeeds, 0.1, kBoundLevel));
}

TEST(FalseAlarm, ChiSquareOnFloat16LambertRejectsNoMoreThanItsLevel) {
    expectNoMoreThanTheLevel(measure("lambert", directionAtDegrees(37, 20), DeclaredPrecision::Float16));
}

TEST(FalseAlarm, ChiSquareOnFloat16GgxSchlickRejectsNoMoreThanItsLevel) {
    expectNoMoreThanTheLevel(measure("cook-torrance-ggx-smith-correlated-schlick", directionAtDegrees(37, 20),
                                     DeclaredPrecision::Float16));
}

TEST(FalseAlarm, ChiSquareOnFloat16BlinnPhongRejectsNoMoreThanItsLevel) {
    expectNoMoreThanTheLevel(measure("blinn-phong-normalized", directionAtDegrees(37, 20), DeclaredPrecision::Float16));
}

}  // namespace
}  // namespace shadecheck
