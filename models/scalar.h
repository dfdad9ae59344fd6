// Scalar helpers written once for float, double, long double and SIMD batch types.
#pragma once

#include <cmath>
#include <limits>
#include <numbers>
#include <type_traits>
#include <utility>

namespace shadecheck {

// The element type: T itself for scalars, the lane type for SIMD batches.
template <typename T, typename = void>
struct LaneTypeOf {
    using type = T;
};
template <typename T>
struct LaneTypeOf<T, std::void_t<typename T::value_type>> {
    using type = typename T::value_type;
};
template <typename T>
using LaneType = typename LaneTypeOf<T>::type;

// What a comparison of two T yields: bool for scalars, a lane mask for SIMD batches.
template <typename T>
using Mask = decltype(std::declval<T>() > std::declval<T>());

template <typename T>
inline constexpr T kPi = std::numbers::pi_v<T>;
template <typename T>
inline constexpr T kInvPi = std::numbers::inv_pi_v<T>;

// π and 1/π as a T that may be a SIMD batch, made where used: a batch constant held in a variable
// would be built by a dynamic initialiser, which runs its ISA's instructions at start-up on any
// CPU (cmake/CheckNoStaticInitialisers.cmake). The formulas templated on T use these.
template <typename T>
constexpr T pi() {
    return T(kPi<LaneType<T>>);
}
template <typename T>
constexpr T invPi() {
    return T(kInvPi<LaneType<T>>);
}

// Converts a double (a parameter value) to the scalar type T, which may be a SIMD batch: batches
// are built from their lane type, so the narrowing is explicit and happens once.
template <typename T, typename From>
constexpr T convertScalar(From x) {
    if constexpr (requires { typename T::value_type; }) {
        return T(static_cast<typename T::value_type>(x));
    } else {
        return static_cast<T>(x);
    }
}

// Branch-free choice: scalar form of the SIMD select, so a formula written with `select` compiles
// for scalar types and for batch types alike.
template <typename T>
constexpr T select(bool condition, T ifTrue, T ifFalse) {
    return condition ? ifTrue : ifFalse;
}

// select(condition, ifTrue(), ifFalse), calling ifTrue() only where a scalar condition holds, or
// for a batch where it holds in some lane: work (a pow, an acos) whose every lane would be
// discarded is skipped, as a scalar formula skips it.
template <typename M, typename F, typename T>
T selectComputed(const M& condition, F&& ifTrue, T ifFalse) {
    if constexpr (std::is_arithmetic_v<M>) {  // bool, or the int of a scalar `a & b`
        return condition ? T(ifTrue()) : ifFalse;
    } else {
        if (none(condition)) return ifFalse;  // xsimd::none, found by argument-dependent lookup
        return select(condition, T(ifTrue()), ifFalse);
    }
}

// a·b + c rounded once (IEEE 754 fusedMultiplyAdd): std::fma for scalars; models/simd.h
// specialises it for batches with the lane-wise FMA instruction. Scalar and batch code then
// round alike, so their results still agree to the bit.
template <typename T>
struct FusedMultiplyAdd {
    static T apply(T a, T b, T c) {
        using std::fma;
        return fma(a, b, c);
    }
};
template <typename T>
T mulAdd(T a, T b, T c) {
    return FusedMultiplyAdd<T>::apply(a, b, c);
}

// std::clamp's result (NaN stays NaN) written with select, so it compiles for batches too.
template <typename T>
T clampTo(T x, T low, T high) {
    return select(x < low, low, select(high < x, high, x));
}

template <typename T>
constexpr T sqr(T x) {
    return x * x;
}

template <typename T>
constexpr T clamp01(T x) {
    using std::max;
    using std::min;
    return min(max(x, T(0)), T(1));
}

// Integer power by repeated squaring; exact for small n and cheaper than std::pow.
template <typename T>
constexpr T powInt(T x, unsigned n) {
    T result(1);
    while (n != 0) {
        if (n & 1u) result *= x;
        x *= x;
        n >>= 1u;
    }
    return result;
}

// pow(x, y), taken by repeated squaring (powInt) where y is a SIMD batch holding the same whole
// number up to 1024 in every lane: a finish shared by a whole packet, with phong_size 30 or
// roughness 0.02. That is about ten multiplications against the dozens of operations of a
// batch's exp(y·log x), and within (y − 1)·2⁻⁵³ of the exact power (each squaring doubles the
// relative error so far, each product adds one rounding), far below a float image's step.
// Scalars, and batches whose exponents differ or are fractional, take pow itself.
template <typename T>
T powSharedExponent(T x, T y) {
    using std::pow;
    if constexpr (requires { y.get(0); }) {
        constexpr double kLargestSquared = 1024;
        const double n = double(y.get(0));
        if (n >= 0 && n <= kLargestSquared && n == std::floor(n) && all(y == T(n)))
            return powInt(x, unsigned(n));
    }
    return pow(x, y);
}

// Whether T's lanes are a narrow format (binary16: 5 exponent bits, largest 65504, smallest normal
// 2⁻¹⁴), for which the models take the paths that keep their values in range (models/half.h).
template <typename T>
inline constexpr bool kNarrowFormat = std::numeric_limits<LaneType<T>>::max_exponent <= 16;

// x capped at T's largest finite value where T is a narrow format: shading code in half precision
// caps what its format cannot hold (Filament's saturateMediump) rather than let an overflow become
// inf, and inf·0 a NaN. Float and double hold every value a BRDF reaches, so there x is returned
// unchanged (an inf stays inf for the finiteness validator to see).
template <typename T>
T saturateToFormat(T x) {
    if constexpr (kNarrowFormat<T>) {
        const T largest(std::numeric_limits<LaneType<T>>::max());
        return select(x > largest, largest, x);
    } else {
        return x;
    }
}

// The largest T below 1: 1 − ε/2.
template <typename T>
constexpr T belowOneOf() {
    return T(1) - std::numeric_limits<T>::epsilon() / T(2);
}

// How far below zero (or beyond ±1 for acos/asin) an argument may fall and still count as
// rounding. The arguments these helpers see are built from unit vectors (1 - cos², dot products),
// whose rounding error is a few ulps; a thousand ulps is far beyond rounding and far below any
// real bug. In binary16 a thousand ulps is 1, so there the slack is 2⁻⁶ (16 ulps).
template <typename T>
inline constexpr T kDomainSlack = kNarrowFormat<T> ? T(16) * std::numeric_limits<T>::epsilon()
                                                   : T(1024) * std::numeric_limits<T>::epsilon();

// sqrt that clamps tiny negative rounding residue to 0 and reports a gross domain error as NaN,
// so it propagates to the finiteness validator instead of being hidden.
// Branch-free, so that it compiles for batches; a NaN argument stays NaN.
template <typename T>
T safeSqrt(T x) {
    using std::sqrt;
    using Lane = LaneType<T>;
    T root = sqrt(select(x < T(0), T(0), x));
    return select(x < convertScalar<T>(-kDomainSlack<Lane>), T(std::numeric_limits<Lane>::quiet_NaN()), root);
}

// acos clamping |x| ≤ 1 + slack to [-1, 1]; NaN for a gross domain error.
template <typename T>
T safeAcos(T x) {
    using std::acos;
    if (x > T(1) + kDomainSlack<T> || x < T(-1) - kDomainSlack<T>)
        return std::numeric_limits<T>::quiet_NaN();
    return acos(x > T(1) ? T(1) : (x < T(-1) ? T(-1) : x));
}

// asin with the same contract as safeAcos.
template <typename T>
T safeAsin(T x) {
    using std::asin;
    if (x > T(1) + kDomainSlack<T> || x < T(-1) - kDomainSlack<T>)
        return std::numeric_limits<T>::quiet_NaN();
    return asin(x > T(1) ? T(1) : (x < T(-1) ? T(-1) : x));
}

}  // namespace shadecheck
