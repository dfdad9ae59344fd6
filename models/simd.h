// SIMD batch support for the models: lets the one formula of a model be instantiated with an
// xsimd batch (8 floats on AVX2, 16 on AVX-512) for structure-of-arrays evaluation.
//
// Include only in translation units built for one instruction set (see bench/CMakeLists.txt):
// the scalar instantiations of inline functions must never be compiled with a wider ISA than the
// rest of the program.
#pragma once

#include <xsimd/xsimd.hpp>

#include <array>
#include <cstdint>
#include <type_traits>

#include "models/direction_arrays.h"
#include "models/isa.h"
#include "models/pow.h"
#include "models/scalar.h"
#include "models/vec.h"

namespace shadecheck {

// The ISA an xsimd architecture stands for: how a per-ISA kernel translation unit names itself.
template <class Arch>
constexpr Isa isaOfArch() {
    if constexpr (std::is_base_of_v<xsimd::avx512f, Arch>)
        return Isa::Avx512;
    else if constexpr (std::is_base_of_v<xsimd::avx2, Arch>)
        return Isa::Avx2;
    else if constexpr (std::is_base_of_v<xsimd::sse4_2, Arch>)
        return Isa::Sse42;
    else
        return Isa::Sse2;
}

// a·b + c rounded once to float, for two lanes held as doubles, with SSE2 alone (no FMA unit):
// the product of two floats is exact in double; the sum is rounded to odd in double (Knuth's
// TwoSum gives its exact error e; an inexact sum is truncated toward zero and its last bit set);
// the final rounding to float is then the correctly rounded a·b + c, since double carries more
// than 2·24 + 1 bits (Boldo & Melquiond, "Emulation of FMA and correctly rounded sums: proved
// algorithms using rounding to odd", IEEE Trans. Computers 57(4), 2008, Theorem 1).
inline __m128d productSumRoundedToOdd(__m128d a, __m128d b, __m128d c) {
    const __m128d product = _mm_mul_pd(a, b);
    const __m128d sum = _mm_add_pd(product, c);
    const __m128d cPart = _mm_sub_pd(sum, product);
    const __m128d error = _mm_add_pd(_mm_sub_pd(product, _mm_sub_pd(sum, cPart)), _mm_sub_pd(c, cPart));
    // Inexact: a nonzero error (a NaN error means an infinite or NaN sum, which stays as it is).
    const __m128i inexact = _mm_castpd_si128(_mm_and_pd(_mm_cmpneq_pd(error, _mm_setzero_pd()), _mm_cmpord_pd(error, error)));
    // The sum lies beyond the exact value (error of the other sign) exactly when truncation
    // toward zero is one step down in magnitude: the all-ones mask is −1 on the bit pattern.
    const __m128i beyond = _mm_castpd_si128(_mm_cmplt_pd(_mm_mul_pd(sum, error), _mm_setzero_pd()));
    const __m128i bits = _mm_castpd_si128(sum);
    const __m128i odd = _mm_or_si128(_mm_add_epi64(bits, beyond), _mm_set1_epi64x(1));
    return _mm_castsi128_pd(_mm_or_si128(_mm_andnot_si128(inexact, bits), _mm_and_si128(inexact, odd)));
}

inline __m128 fusedMultiplyAddSse2(__m128 a, __m128 b, __m128 c) {
    const __m128d low = productSumRoundedToOdd(_mm_cvtps_pd(a), _mm_cvtps_pd(b), _mm_cvtps_pd(c));
    const __m128 high4 = _mm_movehl_ps(a, a), highB = _mm_movehl_ps(b, b), highC = _mm_movehl_ps(c, c);
    const __m128d high = productSumRoundedToOdd(_mm_cvtps_pd(high4), _mm_cvtps_pd(highB), _mm_cvtps_pd(highC));
    return _mm_movelh_ps(_mm_cvtpd_ps(low), _mm_cvtpd_ps(high));
}

// One rounding per a·b + c in every lane, as std::fma gives the scalar path. xsimd 8.1's fma has
// no AVX-512 kernel, and without an FMA unit (SSE2 to SSE4.2) falls back to a·b + c rounded twice:
// AVX-512 calls the instruction itself, and the SSE kernels round once through double.
template <class A>
struct FusedMultiplyAdd<xsimd::batch<float, A>> {
    using Batch = xsimd::batch<float, A>;
    static Batch apply(Batch a, Batch b, Batch c) {
        if constexpr (std::is_base_of_v<xsimd::avx512f, A>) return Batch(_mm512_fmadd_ps(a, b, c));
        else if constexpr (std::is_base_of_v<xsimd::fma3<xsimd::avx2>, A>) return xsimd::fma(a, b, c);
        else if constexpr (std::is_base_of_v<xsimd::sse2, A> && Batch::size == 4) return Batch(fusedMultiplyAddSse2(a, b, c));
        else static_assert(sizeof(A) == 0, "no single-rounding fma for this instruction set");
    }
};

// Exponent/mantissa split (with the 8-entry table look-up of the log reduction, models/pow.h)
// and 2^k scaling on the float bit pattern (IEEE 754 binary32), as ExponentOps<float> does. Inputs
// are positive normal floats (PolynomialPow clamps x ≥ 1e-30), and k ≥ −200.
template <class A>
struct ExponentOps<xsimd::batch<float, A>> {
    using Batch = xsimd::batch<float, A>;
    using Int = xsimd::batch<std::int32_t, A>;

    // table[index & 7] in every lane: one permute on AVX2 and AVX-512 (whose 16-entry permute
    // sees the table twice, so bit 3 of the index does not matter), lane by lane elsewhere. The
    // permutes' intrinsics are declared only where the translation unit's ISA has them.
    static Batch lookup(const std::array<float, 8>& table, Int index) {
#if defined(__AVX512F__)
        if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
            __m512 twice = _mm512_broadcast_f32x8(_mm256_loadu_ps(table.data()));
            return Batch(_mm512_permutexvar_ps(index, twice));
        } else
#endif
#if defined(__AVX2__)
        if constexpr (std::is_base_of_v<xsimd::avx2, A>) {
            return Batch(_mm256_permutevar8x32_ps(_mm256_loadu_ps(table.data()), index));
        } else
#endif
        {
            alignas(A::alignment()) std::int32_t j[Batch::size];
            alignas(A::alignment()) float value[Batch::size];
            (index & Int(7)).store_aligned(j);
            for (std::size_t lane = 0; lane < Batch::size; ++lane) value[lane] = table[std::size_t(j[lane])];
            return Batch::load_aligned(value);
        }
    }

    static Batch split(Batch x, Batch& exponent, Batch& inverseCentre, Batch& log2Centre) {
        Int bits = xsimd::bitwise_cast<Int>(x);
        Int offset = bits - Int(ExponentOps<float>::kLowBits);
        Int j = offset >> 20;
        exponent = xsimd::to_float(offset >> 23);  // arithmetic shift: ⌊offset/2^23⌋
        inverseCentre = lookup(kLogReduction<float>.inverseCentre, j);
        log2Centre = lookup(kLogReduction<float>.log2Centre, j);
        return xsimd::bitwise_cast<Batch>(bits - (offset & Int(std::int32_t(0xff800000u))));
    }
    // For k ≤ −127 the clamped exponent field is 0, so 2^k reads as +0 and x·2^k = 0: the
    // scalar version's explicit zero, without a compare and select.
    static Batch scaleByPowerOfTwo(Batch x, Batch k) {
        Int ki = xsimd::to_int(xsimd::max(k, Batch(-127.0f)));
        return x * xsimd::bitwise_cast<Batch>((ki + Int(127)) << 23);
    }
    static Batch roundToInteger(Batch x) { return xsimd::nearbyint(x); }
};

// Evaluates `model` (instantiated with batch type Batch) for n direction pairs, writing the green
// channel (n must be a multiple of Batch::size; all arrays aligned to the batch width).
// The model is copied into a local whose address never escapes: otherwise the stores to `out`
// might alias its parameters, and the compiler would reload them (and recompute what depends
// only on them) in every iteration.
template <class Batch, class Model>
void evalGreenBatch(const Model& model, DirectionArrays<typename Batch::value_type> wi,
                    DirectionArrays<typename Batch::value_type> wo, typename Batch::value_type* out,
                    std::size_t n) {
    const Model local = model;
    for (std::size_t i = 0; i < n; i += Batch::size) {
        Vec3<Batch> a = wi.template loadAligned<Batch>(i);
        Vec3<Batch> b = wo.template loadAligned<Batch>(i);
        local.eval(a, b).g.store_aligned(out + i);
    }
}

// The same, writing all three channels.
template <class Batch, class Model>
void evalRgbBatch(const Model& model, DirectionArrays<typename Batch::value_type> wi,
                  DirectionArrays<typename Batch::value_type> wo, ChannelArrays<typename Batch::value_type> out,
                  std::size_t n) {
    const Model local = model;
    for (std::size_t i = 0; i < n; i += Batch::size) {
        const auto f = local.eval(wi.template loadAligned<Batch>(i), wo.template loadAligned<Batch>(i));
        f.r.store_aligned(out.r + i);
        f.g.store_aligned(out.g + i);
        f.b.store_aligned(out.b + i);
    }
}

}  // namespace shadecheck
