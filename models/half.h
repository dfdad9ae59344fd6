// IEEE 754 binary16 ("half", GLSL mediump at its narrowest) as a scalar type for the float16
// instantiation of the built-in models, so that they are judged at half precision as a mobile
// shader computes them.
//
// Every operation is done in float and rounded once to binary16. For +, −, ×, ÷ and √ that is the
// correctly rounded binary16 result: rounding twice is innocuous when the wider format has at
// least 2p + 2 significand bits (Figueroa 1995, "When is double rounding innocuous?"), and float's
// 24 = 2·11 + 2. Library functions (pow, exp, cos, …) are float's, rounded to binary16: within
// an ulp of half, as a GPU's half-precision transcendentals are. Storage is GCC and Clang's
// _Float16 (x86-64 with SSE2, so every x86-64 CPU); arithmetic does not rely on the compiler's
// own _Float16 support, which libstdc++ 12 lacks.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <type_traits>

namespace shadecheck {

class Half {
public:
    Half() = default;
    template <typename A>
        requires std::is_arithmetic_v<A>
    constexpr explicit Half(A x) : value_(static_cast<_Float16>(x)) {}

    static constexpr Half fromBits(std::uint16_t bits) {
        Half h;
        h.value_ = std::bit_cast<_Float16>(bits);
        return h;
    }

    template <typename A>
        requires std::is_arithmetic_v<A>
    constexpr explicit operator A() const { return static_cast<A>(value_); }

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
    constexpr float wide() const { return static_cast<float>(value_); }
    _Float16 value_{};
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
