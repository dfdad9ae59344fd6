// Policies for x^n in the cosine-power lobes: the exact library pow, or a polynomial
// log2/exp2 pow of a chosen degree that trades accuracy for speed (its error is measured by the
// stability validator and the benchmarks, never assumed).
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>

#include "models/scalar.h"

namespace shadecheck {

// The range reduction of the logarithm: x = 2^e·z with z in [kLogReductionLow, 2·kLogReductionLow)
// ≈ [0.70, 1.40), so that 1 lies inside and log x near x = 1 keeps its relative accuracy. That
// interval is cut into 8 pieces j, each with a centre c_j; the polynomial then only sees
// r = z/c_j − 1, |r| ≤ kLogReductionMaxR. Piece j holds
//     j = ⌊16 (z − low)⌋            for z < 1 (pieces 0-4, width 1/16),
//     j = ⌊8 (z − 1) + 4.8125⌋      for z ≥ 1 (pieces 4-7, width 1/8),
// which is what the top three mantissa bits of bits(z) − bits(low) give for a float (the layout
// of Arm's optimized-routines logf). c_j is the midpoint of piece j, except that c_4 = 1 exactly
// (piece 4 = [0.949, 1.023) holds 1), so that r = z − 1 there without rounding.
inline constexpr double kLogReductionLow = 0.69921875;  // bits 0x3f330000 as a float
// The widest |r|: piece 5, [1.0234375, 1.1484375), half-width 1/16 over its centre 1.0859375;
// 1/c_j rounded to the lane type moves r by at most 2^-23 more.
inline constexpr double kLogReductionMaxR = 0.0625 / 1.0859375 + 0x1p-23;

template <typename Lane>
struct LogReductionTable {
    std::array<Lane, 8> inverseCentre;  // 1/c_j rounded to Lane
    std::array<Lane, 8> log2Centre;     // −log2(inverseCentre[j]) (of the rounded value), rounded
};

// ln y for y near 1 in long double at compile time: 2 atanh((y−1)/(y+1)) summed until the terms
// no longer change the sum (|t| ≤ 0.2 here).
constexpr long double compileTimeLog(long double y) {
    long double t = (y - 1) / (y + 1), t2 = t * t, term = t, sum = 0;
    for (int j = 0; j < 60; ++j, term *= t2) sum += term / (2 * j + 1);
    return 2 * sum;
}

template <typename Lane>
inline constexpr LogReductionTable<Lane> kLogReduction = [] {
    LogReductionTable<Lane> table{};
    for (int j = 0; j < 8; ++j) {
        long double centre = j < 4 ? kLogReductionLow + (j + 0.5L) / 16 : (j == 4 ? 1.0L : 1 + (j - 4.3125L) / 8);
        table.inverseCentre[j] = static_cast<Lane>(1 / centre);
        table.log2Centre[j] = static_cast<Lane>(-compileTimeLog(table.inverseCentre[j]) / std::numbers::ln2_v<long double>);
    }
    return table;
}();

// The exponent/mantissa split (with the table look-up of the reduction above) and the scaling by
// 2^k that a polynomial pow needs, for scalar types; models/simd.h specialises it for SIMD
// batches.
template <typename T>
struct ExponentOps {
    // x = z·2^e with z in [low, 2·low); e returned as T, and the table entries of z's piece.
    static T split(T x, T& exponent, T& inverseCentre, T& log2Centre) {
        int e = 0;
        T z = std::frexp(x, &e);  // z in [½, 1)
        if (z < static_cast<T>(kLogReductionLow)) {
            z *= T(2);
            --e;
        }
        exponent = static_cast<T>(e);
        // Both products are exact (z − low and z − 1 are exact by Sterbenz's lemma), so j is the
        // piece the float bit pattern gives. A NaN or infinite x (z = x) takes piece 0 and stays
        // NaN or infinite.
        T piece = z < T(1) ? (z - static_cast<T>(kLogReductionLow)) * T(16) : (z - T(1)) * T(8) + T(4.8125);
        auto j = piece >= T(0) && piece < T(8) ? static_cast<std::size_t>(piece) : std::size_t(0);
        inverseCentre = kLogReduction<T>.inverseCentre[j];
        log2Centre = kLogReduction<T>.log2Centre[j];
        return z;
    }
    static T scaleByPowerOfTwo(T x, T k) { return std::ldexp(x, static_cast<int>(k)); }
    static T roundToInteger(T x) { return std::nearbyint(x); }
};

// The same split and scaling on the float bit pattern (IEEE 754 binary32), as the SIMD
// specialisation in models/simd.h does lane by lane: no library calls, and scalar and batch
// results agree to the bit. Inputs are positive normal floats, k ≥ −200.
template <>
struct ExponentOps<float> {
    static constexpr std::int32_t kLowBits = 0x3f330000;  // kLogReductionLow
    static float split(float x, float& exponent, float& inverseCentre, float& log2Centre) {
        auto bits = std::bit_cast<std::int32_t>(x);
        std::int32_t offset = bits - kLowBits;
        std::int32_t j = (offset >> 20) & 7;
        exponent = static_cast<float>(offset >> 23);  // arithmetic shift: ⌊offset/2^23⌋
        inverseCentre = kLogReduction<float>.inverseCentre[static_cast<std::size_t>(j)];
        log2Centre = kLogReduction<float>.log2Centre[static_cast<std::size_t>(j)];
        return std::bit_cast<float>(bits - (offset & std::int32_t(0xff800000u)));
    }
    static float scaleByPowerOfTwo(float x, float k) {
        if (k < -126.0f) return 0.0f;
        auto biased = static_cast<std::uint32_t>(static_cast<int>(k) + 127);
        return x * std::bit_cast<float>(biased << 23);
    }
    // Round to nearest even by adding and removing 1.5·2^23 (exact for |x| < 2^22; here
    // |x| ≤ 200): the same result as nearbyint without a library call on baseline x86-64.
    // Without -ffast-math the compiler may not fold x + m − m to x.
    static float roundToInteger(float x) {
        constexpr float kMagic = 12582912.0f;
        return (x + kMagic) - kMagic;
    }
};

// std::pow (xsimd::pow for batches): correctly rounded or nearly so, and slow.
struct LibraryPow {
    static std::string suffix() { return ""; }
    template <typename T>
    static T pow(T x, T n) {
        using std::pow;
        return pow(x, n);
    }
};

// c[0] + x(c[1] + x(c[2] + …)) by Horner's rule, one fused multiply-add per degree, unrolled at
// compile time (the coefficients are constants the compiler sees after inlining).
template <typename T, std::size_t N>
T evaluatePolynomial(T x, const std::array<double, N>& c) {
    static_assert(N >= 1);
    return [&]<std::size_t... i>(std::index_sequence<i...>) {
        T p = convertScalar<T>(c[N - 1]);
        ((p = mulAdd(p, x, convertScalar<T>(c[N - 2 - i]))), ...);
        return p;
    }(std::make_index_sequence<N - 1>{});
}

// x^n = 2^(n·log2 x). log2 x = e + log2 c_j + log2(1 + r) after the table reduction above,
// with ln(1 + r) = r − r²/2 + r³/3 − … summed to LogTerms + 1 terms (|r| ≤ 0.058: no division,
// unlike the atanh form (z−1)/(z+1), and a shorter dependency chain); 2^f for |f| ≤ ½ by the
// Taylor polynomial of e^(f ln 2) of degree ExpDegree. Both polynomials are evaluated by Horner's
// rule with fused multiply-adds (scalar and batch alike). The long double instantiation stays
// exact: it is the reference the fast variant is measured against.
template <int LogTerms, int ExpDegree>
struct PolynomialPow {
    static_assert(LogTerms >= 1 && ExpDegree >= 1);

    // log2(1 + r)/r = log2(e)·Σ (−r)^i/(i+1), i = 0 … LogTerms.
    static constexpr std::array<double, LogTerms + 1> kLogSeries = [] {
        std::array<double, LogTerms + 1> c{};
        for (int i = 0; i <= LogTerms; ++i) c[i] = (i % 2 == 0 ? 1.0 : -1.0) * 1.44269504088896340736 / (i + 1);
        return c;
    }();
    // 2^f = Σ (ln 2)^d f^d / d!.
    static constexpr std::array<double, ExpDegree + 1> kExpSeries = [] {
        std::array<double, ExpDegree + 1> c{};
        c[0] = 1.0;
        for (int d = 1; d <= ExpDegree; ++d) c[d] = c[d - 1] * 0.69314718055994530942 / d;
        return c;
    }();

    static std::string suffix() {
        return "-polypow" + std::to_string(LogTerms) + std::to_string(ExpDegree);
    }

    // A priori bound on |pow(x, n) − xⁿ|/xⁿ in exact arithmetic, for positive normal x (the
    // rounding of float arithmetic comes on top):
    //  - log: the tail of ln(1 + r) after LogTerms + 1 terms is below ρ^(K+2)/((K+2)(1 − ρ))
    //    (a geometric series) with ρ = kLogReductionMaxR; log2 c_j is exact up to its rounding;
    //  - exp: 2^f = e^(f ln 2) with |f ln 2| ≤ a = ln2/2; the Taylor tail after degree D is
    //    below a^(D+1)/(D+1)! · 1/(1 − a/(D+2)) absolutely, and relative to 2^f ≥ e^−a, e^a
    //    times that.
    // xⁿ is then off by a factor e^(n·logTail)·(1 + expTail).
    static double errorBound(double n) {
        const double rho = kLogReductionMaxR;
        double logTail = std::pow(rho, LogTerms + 2) / ((LogTerms + 2) * (1 - rho));
        double a = std::log(2.0) / 2;
        double expTail = std::exp(a) * std::pow(a, ExpDegree + 1) / std::tgamma(ExpDegree + 2) / (1 - a / (ExpDegree + 2));
        return std::expm1(n * logTail) + expTail;
    }

    template <typename T>
    static T pow(T x, T n) {
        if constexpr (std::is_same_v<T, long double>) {
            return std::pow(x, n);
        } else {
            using Ops = ExponentOps<T>;
            using std::max;
            T exponent, inverseCentre, log2Centre;
            T z = Ops::split(max(x, T(1e-30f)), exponent, inverseCentre, log2Centre);
            T r = mulAdd(z, inverseCentre, T(-1));
            T log2x = mulAdd(r, evaluatePolynomial(r, kLogSeries), exponent + log2Centre);
            // Below this 2^y underflows to zero in the lane type; clamping keeps k a small integer.
            T y = max(n * log2x, convertScalar<T>(sizeof(LaneType<T>) == 4 ? -200.0 : -1100.0));
            T k = Ops::roundToInteger(y);
            T result = Ops::scaleByPowerOfTwo(evaluatePolynomial(y - k, kExpSeries), k);
            // Results below the smallest normal flush to zero, in scalar and batch code alike:
            // denormal lobe values cost microcode assists and no image can show them.
            result = select(result < convertScalar<T>(std::numeric_limits<LaneType<T>>::min()), T(0), result);
            return select(x > T(0), result, select(n == T(0), T(1), T(0)));
        }
    }
};

}  // namespace shadecheck
