#include "models/half.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <algorithm>

#include "models/rng.h"

namespace shadecheck {
namespace {

// The binary16 value nearest x (ties to even), computed apart from Half: scale x's significand to
// 11 bits and let double's rint round it. Normal range only, which is what the test draws.
double roundToBinary16(double x) {
    int exponent = 0;
    std::frexp(x, &exponent);  // |x| in [2^(e-1), 2^e)
    const double ulp = std::ldexp(1.0, std::max(exponent - 11, -24));
    return std::rint(x / ulp) * ulp;
}

// Each of +, −, ×, ÷ and √ on binary16 values is correctly rounded (double rounding through
// float is innocuous for them; see the header), over a million random operand pairs of magnitude
// 2⁻⁶ to 2⁷, whose results stay in the normal range.
TEST(Half, ArithmeticIsCorrectlyRounded) {
    CounterRng rng(17, 0);
    auto draw = [&] {
        const double magnitude = std::ldexp(1.0 + rng.uniform(), static_cast<int>(rng.uniform() * 12.0) - 6);
        return static_cast<double>(Half(rng.uniform() < 0.5 ? -magnitude : magnitude));
    };
    for (int i = 0; i < 1000000; ++i) {
        const double a = draw(), b = draw();
        const Half ha(a), hb(b);
        ASSERT_EQ(static_cast<double>(ha + hb), roundToBinary16(a + b)) << a << " + " << b;
        ASSERT_EQ(static_cast<double>(ha - hb), roundToBinary16(a - b)) << a << " - " << b;
        ASSERT_EQ(static_cast<double>(ha * hb), roundToBinary16(a * b)) << a << " * " << b;
        ASSERT_EQ(static_cast<double>(ha / hb), roundToBinary16(a / b)) << a << " / " << b;
        ASSERT_EQ(static_cast<double>(sqrt(abs(ha))), roundToBinary16(std::sqrt(std::fabs(a)))) << "sqrt " << a;
    }
}

TEST(Half, LimitsAreBinary16s) {
    using L = std::numeric_limits<Half>;
    EXPECT_EQ(static_cast<double>(L::epsilon()), 0x1p-10);
    EXPECT_EQ(static_cast<double>(L::min()), 0x1p-14);
    EXPECT_EQ(static_cast<double>(L::max()), 65504.0);
    EXPECT_EQ(static_cast<double>(L::lowest()), -65504.0);
    EXPECT_EQ(static_cast<double>(L::denorm_min()), 0x1p-24);
    EXPECT_TRUE(std::isinf(static_cast<double>(L::infinity())));
    EXPECT_TRUE(std::isnan(static_cast<double>(L::quiet_NaN())));
    EXPECT_EQ(static_cast<double>(Half(65520.0)), std::numeric_limits<double>::infinity()) << "overflow rounds to inf";
    EXPECT_EQ(static_cast<double>(Half(1.0) + Half(0x1p-11)), 1.0) << "a tie rounds to even";
    EXPECT_EQ(static_cast<double>(Half(1.0) + Half(0x1.8p-11)), 1.0 + 0x1p-10);
    EXPECT_EQ(static_cast<double>(std::numbers::pi_v<Half>), roundToBinary16(std::numbers::pi));
}

}  // namespace
}  // namespace shadecheck
