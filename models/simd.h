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

#include "models/pow.h"
#include "models/scalar.h"
#include "models/vec.h"

namespace shadecheck {

template <class T, class A>
inline const xsimd::batch<T, A> kPi<xsimd::batch<T, A>>(std::numbers::pi_v<T>);
template <class T, class A>
inline const xsimd::batch<T, A> kInvPi<xsimd::batch<T, A>>(std::numbers::inv_pi_v<T>);

// One rounding per a·b + c in every lane. xsimd 8.1's fma has no AVX-512 kernel and falls back
// to a·b + c rounded twice, so AVX-512 calls the instruction itself.
template <class A>
struct FusedMultiplyAdd<xsimd::batch<float, A>> {
    using Batch = xsimd::batch<float, A>;
    static Batch apply(Batch a, Batch b, Batch c) {
        if constexpr (std::is_base_of_v<xsimd::avx512f, A>) return Batch(_mm512_fmadd_ps(a, b, c));
        else return xsimd::fma(a, b, c);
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
    // sees the table twice, so bit 3 of the index does not matter), lane by lane elsewhere.
    static Batch lookup(const std::array<float, 8>& table, Int index) {
        if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
            __m512 twice = _mm512_broadcast_f32x8(_mm256_loadu_ps(table.data()));
            return Batch(_mm512_permutexvar_ps(index, twice));
        } else if constexpr (std::is_base_of_v<xsimd::avx2, A>) {
            return Batch(_mm256_permutevar8x32_ps(_mm256_loadu_ps(table.data()), index));
        } else {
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

// Directions as three arrays (structure of arrays), the layout batch evaluation streams.
template <typename T>
struct DirectionArrays {
    const T* x;
    const T* y;
    const T* z;

    template <class Batch>
    Vec3<Batch> loadAligned(std::size_t i) const {
        return {Batch::load_aligned(x + i), Batch::load_aligned(y + i), Batch::load_aligned(z + i)};
    }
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

}  // namespace shadecheck
