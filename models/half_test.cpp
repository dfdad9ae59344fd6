#include "models/half.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <algorithm>
#include <bit>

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

// Every binary16 value converts to float and back to the same bits (NaNs to the quiet NaN).
TEST(Half, EveryBinary16RoundTrips) {
    for (std::uint32_t bits = 0; bits <= 0xffffu; ++bits) {
        const auto h = static_cast<std::uint16_t>(bits);
        const float value = halfBitsToFloat(h);
        if (std::isnan(value)) {
            EXPECT_EQ(roundToHalfBits(value) & 0x7e00u, 0x7e00u) << std::hex << bits;
            continue;
        }
        ASSERT_EQ(roundToHalfBits(value), h) << std::hex << bits << " = " << value;
    }
}

// Rounding at the edges of the format: subnormals, their ties, the smallest normal, overflow.
TEST(Half, RoundsSubnormalsTiesAndOverflowToNearestEven) {
    EXPECT_EQ(roundToHalfBits(0x1p-25), 0x0000u) << "half the smallest subnormal: a tie, to even (zero)";
    EXPECT_EQ(roundToHalfBits(0x1.000001p-25), 0x0001u);
    EXPECT_EQ(roundToHalfBits(-0x1.8p-24), 0x8002u) << "1.5 subnormal ulps: a tie, to even (2)";
    EXPECT_EQ(roundToHalfBits(0x1.ff8p-15), 0x03ffu) << "the largest subnormal, 1023 * 2^-24";
    EXPECT_EQ(roundToHalfBits(0x1.ffcp-15), 0x0400u) << "1023.5 * 2^-24: a tie, to even, out of the subnormals";
    EXPECT_EQ(roundToHalfBits(65519.99), 0x7bffu);
    EXPECT_EQ(roundToHalfBits(65520.0), 0x7c00u);
    EXPECT_EQ(roundToHalfBits(1e300), 0x7c00u);
    EXPECT_EQ(roundToHalfBits(-0.0), 0x8000u);
    EXPECT_EQ(roundToHalfBits(1e-300), 0x0000u);
    EXPECT_EQ(roundToHalfBits(std::numeric_limits<double>::denorm_min()), 0x0000u);
}

#if defined(__FLT16_MAX__)
// Where the compiler has _Float16 (GCC on x86-64), its conversion agrees with Half's on a
// million doubles spread over every binade binary16 touches, and on every half-way point.
TEST(Half, AgreesWithTheCompilersFloat16) {
    CounterRng rng(29, 0);
    for (int i = 0; i < 1000000; ++i) {
        const double x = std::ldexp(rng.uniform() - 0.5, static_cast<int>(rng.uniform() * 50.0) - 30);
        ASSERT_EQ(roundToHalfBits(x), std::bit_cast<std::uint16_t>(static_cast<_Float16>(x))) << x;
    }
    for (std::uint32_t bits = 0; bits < 0x7bffu; ++bits) {
        const double tie = (static_cast<double>(halfBitsToFloat(static_cast<std::uint16_t>(bits))) +
                            static_cast<double>(halfBitsToFloat(static_cast<std::uint16_t>(bits + 1)))) / 2.0;
        ASSERT_EQ(roundToHalfBits(tie), std::bit_cast<std::uint16_t>(static_cast<_Float16>(tie))) << tie;
    }
}
#endif

}  // namespace
}  // namespace shadecheck
