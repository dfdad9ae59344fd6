// IEEE 754 binary16 ("half", GLSL mediump at its narrowest) as a scalar type for the float16
// instantiation of the built-in models, so that they are judged at half precision as a mobile
// shader computes them.
//
// Every operation is done in float and rounded once to binary16. For +, −, ×, ÷ and √ that is the
// correctly rounded binary16 result: rounding twice is innocuous when the wider format has at
// least 2p + 2 significand bits (Figueroa 1995, "When is double rounding innocuous?"), and float's
// 24 = 2·11 + 2. Library functions (pow, exp, cos, …) are float's, rounded to binary16: within
// an ulp of half, as a GPU's half-precision transcendentals are. Storage is the 16 bits, converted
// here rather than by the compiler's _Float16, which clang 14 (the fuzz build) lacks on x86 and
// libstdc++ 12 has no maths for.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>

namespace shadecheck {

// x rounded to the nearest binary16 value, ties to even (IEEE 754 roundTiesToEven): its bits.
// Beyond the largest finite value x rounds to infinity; NaN stays NaN (quiet).
constexpr std::uint16_t roundToHalfBits(double x) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    const auto sign = static_cast<std::uint16_t>((bits >> 48) & 0x8000u);
    const std::uint64_t magnitude = bits & 0x7fff'ffff'ffff'ffffu;
    if (magnitude >= 0x7ff0'0000'0000'0000u)
        return static_cast<std::uint16_t>(sign | (magnitude > 0x7ff0'0000'0000'0000u ? 0x7e00u : 0x7c00u));
    const int exponent = static_cast<int>(magnitude >> 52) - 1023;
    if (exponent < -25) return sign;  // below half the smallest subnormal 2⁻²⁴: rounds to zero
    if (exponent > 15) return static_cast<std::uint16_t>(sign | 0x7c00u);
    // The significand with its leading bit (a double subnormal has exponent −1023 and was returned).
    const std::uint64_t significand = (magnitude & 0x000f'ffff'ffff'ffffu) | (1ull << 52);
    // Keep 11 bits for a normal result, fewer for a subnormal one (its exponent is fixed at −14).
    const int drop = 42 + (exponent < -14 ? -14 - exponent : 0);
    std::uint64_t kept = significand >> drop;
    const std::uint64_t rest = significand & ((1ull << drop) - 1), halfway = 1ull << (drop - 1);
    if (rest > halfway || (rest == halfway && (kept & 1u))) ++kept;
    if (exponent < -14) return static_cast<std::uint16_t>(sign | kept);  // 2¹⁰ after rounding is 2⁻¹⁴'s bits
    // kept ∈ [2¹⁰, 2¹¹]: the biased exponent plus the leading bit carries a rounding up to 2¹¹.
    const std::uint64_t result = (static_cast<std::uint64_t>(exponent + 14) << 10) + kept;
    return static_cast<std::uint16_t>(sign | (result >= 0x7c00u ? 0x7c00u : result));
}

// The binary16 value with these bits, exactly, as a float.
constexpr float halfBitsToFloat(std::uint16_t h) {
    const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
    const std::uint32_t exponent = (h >> 10) & 0x1fu, fraction = h & 0x3ffu;
    if (exponent == 0) {  // zero or subnormal: fraction · 2⁻²⁴, exact in float
        const float value = static_cast<float>(fraction) * 0x1p-24f;
        return sign ? -value : value;
    }
    const std::uint32_t wideExponent = exponent == 31 ? 255 : exponent + 112;  // rebias 15 → 127
    return std::bit_cast<float>(sign | (wideExponent << 23) | (fraction << 13));
}

class Half {
public:
    Half() = default;
    template <typename A>
        requires std::is_arithmetic_v<A>
    // From long double through double: differs from one rounding only within 2⁻⁵³ of a tie.
    constexpr explicit Half(A x) : bits_(roundToHalfBits(static_cast<double>(x))) {}

    static constexpr Half fromBits(std::uint16_t bits) {
        Half h;
        h.bits_ = bits;
        return h;
    }
    constexpr std::uint16_t bits() const { return bits_; }

    template <typename A>
        requires std::is_arithmetic_v<A>
    constexpr explicit operator A() const { return static_cast<A>(wide()); }

    friend constexpr Half operator+(Half a, Half b) { return Half(a.wide() + b.wide()); }
    friend constexpr Half operator-(Half a, Half b) { return Half(a.wide() - b.wide()); }
    friend constexpr Half operator*(Half a, Half b) { return Half(a.wide() * b.wide()); }
    friend constexpr Half operator/(Half a, Half b) { return Half(a.wide() / b.wide()); }
    friend constexpr Half operator-(Half a) { return Half(-a.wide()); }
    Half& operator+=(Half b) { return *this = *this + b; }
    Half& operator-=(Half b) { return *this = *this - b; }
    Half& operator*=(Half b) { return *this = *this * b; }
    Half& operator/=(Half b) { return *this = *this / b; }

    friend constexpr bool operator==(Half a, Half b) { return a.wide() == b.wide(); }
    friend constexpr bool operator<(Half a, Half b) { return a.wide() < b.wide(); }
    friend constexpr bool operator>(Half a, Half b) { return a.wide() > b.wide(); }
    friend constexpr bool operator<=(Half a, Half b) { return a.wide() <= b.wide(); }
    friend constexpr bool operator>=(Half a, Half b) { return a.wide() >= b.wide(); }

    // Found by argument-dependent lookup where the models write `using std::sqrt; sqrt(x)`.
    friend Half sqrt(Half x) { return Half(std::sqrt(x.wide())); }
    friend Half pow(Half x, Half y) { return Half(std::pow(x.wide(), y.wide())); }
    friend Half exp(Half x) { return Half(std::exp(x.wide())); }
    friend Half log(Half x) { return Half(std::log(x.wide())); }
    friend Half log1p(Half x) { return Half(std::log1p(x.wide())); }
    friend Half expm1(Half x) { return Half(std::expm1(x.wide())); }
    friend Half sin(Half x) { return Half(std::sin(x.wide())); }
    friend Half cos(Half x) { return Half(std::cos(x.wide())); }
    friend Half tan(Half x) { return Half(std::tan(x.wide())); }
    friend Half acos(Half x) { return Half(std::acos(x.wide())); }
    friend Half asin(Half x) { return Half(std::asin(x.wide())); }
    friend Half atan(Half x) { return Half(std::atan(x.wide())); }
    friend Half atan2(Half y, Half x) { return Half(std::atan2(y.wide(), x.wide())); }
    friend Half erfc(Half x) { return Half(std::erfc(x.wide())); }
    friend Half abs(Half x) { return Half(std::fabs(x.wide())); }
    friend Half fabs(Half x) { return abs(x); }
    friend Half copysign(Half x, Half y) { return Half(std::copysign(x.wide(), y.wide())); }
    // a·b + c in double (where a·b is exact), then rounded to binary16.
    friend Half fma(Half a, Half b, Half c) {
        return Half(std::fma(static_cast<double>(a), static_cast<double>(b), static_cast<double>(c)));
    }
    friend bool isfinite(Half x) { return std::isfinite(x.wide()); }
    friend bool isnan(Half x) { return std::isnan(x.wide()); }

private:
    constexpr float wide() const { return halfBitsToFloat(bits_); }
    std::uint16_t bits_ = 0;
};

static_assert(sizeof(Half) == 2, "a 2-byte type is what precisionOf<T> calls float16");

}  // namespace shadecheck

template <>
class std::numeric_limits<shadecheck::Half> {
    using Half = shadecheck::Half;

public:
    static constexpr bool is_specialized = true;
    static constexpr bool is_signed = true;
    static constexpr bool is_integer = false;
    static constexpr bool is_exact = false;
    static constexpr bool has_infinity = true;
    static constexpr bool has_quiet_NaN = true;
    static constexpr bool is_iec559 = true;
    static constexpr int digits = 11;
    static constexpr int radix = 2;
    static constexpr int min_exponent = -13;
    static constexpr int max_exponent = 16;
    static constexpr Half min() noexcept { return Half::fromBits(0x0400); }         // 2⁻¹⁴
    static constexpr Half max() noexcept { return Half::fromBits(0x7bff); }         // 65504
    static constexpr Half lowest() noexcept { return Half::fromBits(0xfbff); }      // −65504
    static constexpr Half epsilon() noexcept { return Half::fromBits(0x1400); }     // 2⁻¹⁰
    static constexpr Half denorm_min() noexcept { return Half::fromBits(0x0001); }  // 2⁻²⁴
    static constexpr Half infinity() noexcept { return Half::fromBits(0x7c00); }
    static constexpr Half quiet_NaN() noexcept { return Half::fromBits(0x7e00); }
    static constexpr Half round_error() noexcept { return Half(0.5); }
};

// [math.constants]/2 allows specialising the constants for a program-defined type.
template <>
inline constexpr shadecheck::Half std::numbers::pi_v<shadecheck::Half> = shadecheck::Half(std::numbers::pi);
template <>
inline constexpr shadecheck::Half std::numbers::inv_pi_v<shadecheck::Half> = shadecheck::Half(std::numbers::inv_pi);
