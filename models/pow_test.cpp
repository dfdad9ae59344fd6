#include "models/pow.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "models/rng.h"

namespace shadecheck {
namespace {

template <int K, int D>
void expectWithinBound(double n) {
    double bound = PolynomialPow<K, D>::errorBound(n);  // the a priori bound, models/pow.h
    double worst = 0;
    for (std::uint64_t i = 0; i < 20000; ++i) {
        CounterRng rng(11, i);
        double x = std::max(1e-6, rng.uniform<double>());
        double exact = std::pow(x, n);
        if (exact < 1e-280) continue;
        double got = PolynomialPow<K, D>::pow(x, n);
        worst = std::max(worst, std::abs(got - exact) / exact);
    }
    // In double the rounding of y = n·log2 x adds |y|·2^-52 relative, negligible against the
    // bound for the exponents tested; 1% slack covers the bound's first-order expansion.
    EXPECT_LE(worst, 1.01 * bound + 1e-13) << "K=" << K << " D=" << D << " n=" << n;
    // The bound is not vacuous: the approximation error is visible at the lowest degrees.
    if constexpr (K == 2) {
        EXPECT_GT(worst, 0.01 * bound);
    }
}

TEST(PolynomialPow, ErrorStaysWithinItsAPrioriBound) {
    for (double n : {1.0, 8.0, 32.0, 1000.0}) {
        expectWithinBound<2, 4>(n);
        expectWithinBound<3, 5>(n);
        expectWithinBound<4, 7>(n);
    }
}

TEST(PolynomialPow, EdgeCasesMatchPow) {
    using P = PolynomialPow<3, 5>;
    EXPECT_EQ(P::pow(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(P::pow(0.0f, 5.0f), 0.0f);
    EXPECT_EQ(P::pow(1.0f, 1e6f), 1.0f);
    EXPECT_EQ(P::pow(0.5f, 1000.0f), 0.0f) << "underflow to zero, not a denormal or garbage";
    EXPECT_TRUE(std::isfinite(P::pow(1e-38f, 3.0f)));
    EXPECT_EQ(P::pow(0.3L, 2.0L), std::pow(0.3L, 2.0L)) << "the long double reference stays exact";
}

// The float bit-pattern split (what the batch code does lane by lane) and the value-domain split
// of the double instantiation cut z into the same pieces, and every piece keeps |r| = |z/c − 1|
// within the kLogReductionMaxR the error bound assumes.
TEST(PolynomialPow, LogReductionAgreesBetweenFloatAndDouble) {
    double widest = 0;
    for (std::uint64_t i = 0; i < 200000; ++i) {
        CounterRng rng(12, i);
        float x = i < 4 ? std::array{1.0f, 0.69921875f, 0.6992187f, 1.3984374f}[i]
                        : std::ldexp(1.0f + rng.uniform<float>(), int(rng.uniform<float>() * 200) - 120);
        float e32, inverse32, log32;
        double e64, inverse64, log64;
        float z32 = ExponentOps<float>::split(x, e32, inverse32, log32);
        double z64 = ExponentOps<double>::split(double(x), e64, inverse64, log64);
        ASSERT_EQ(double(z32), z64) << "x=" << x;
        ASSERT_EQ(double(e32), e64) << "x=" << x;
        ASSERT_EQ(inverse32, float(inverse64)) << "x=" << x << " z=" << z32;
        ASSERT_EQ(double(z32) * std::ldexp(1.0, int(e32)), double(x));
        ASSERT_GE(z64, kLogReductionLow);
        ASSERT_LT(z64, 2 * kLogReductionLow);
        widest = std::max(widest, std::abs(z64 * inverse64 - 1));
        EXPECT_NEAR(double(log32), -std::log2(double(inverse32)), 6e-8) << "x=" << x;
    }
    EXPECT_LE(widest, kLogReductionMaxR);
    EXPECT_GT(widest, 0.99 * (kLogReductionMaxR - 0x1p-23)) << "the stated maximum is reached";
    float e, inverse, log2c;
    EXPECT_EQ(ExponentOps<float>::split(1.0f, e, inverse, log2c), 1.0f);
    EXPECT_EQ(inverse, 1.0f) << "the piece holding 1 has centre 1: log x near 1 stays relative";
    EXPECT_EQ(log2c, 0.0f);
}

TEST(PolynomialPow, NamesItsDegrees) {
    EXPECT_EQ((PolynomialPow<3, 5>::suffix()), "-polypow35");
    EXPECT_EQ(LibraryPow::suffix(), "");
}

}  // namespace
}  // namespace shadecheck
