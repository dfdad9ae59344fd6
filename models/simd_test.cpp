// The batch instantiation of a model is the same formula as the scalar one: with the same
// operation order and correctly rounded +, ×, ÷, √ in both, the results agree to the bit.
// Built for AVX2 (x86-64-v3) and for AVX-512 (x86-64-v4), each as its own executable; see
// models/CMakeLists.txt.
#include "models/simd.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>

#include "models/blinn_phong.h"
#include "models/cook_torrance.h"
#include "models/lambert.h"
#include "models/phong.h"
#include "models/rng.h"
#include "models/warps.h"

namespace shadecheck {
namespace {

using Batch = xsimd::batch<float>;

TEST(Simd, PolynomialPowBatchEqualsScalarToTheBit) {
    alignas(64) float x[Batch::size], n[Batch::size], out[Batch::size];
    for (std::uint64_t i = 0; i < 20000; ++i) {
        CounterRng rng(21, i);
        for (std::size_t lane = 0; lane < Batch::size; ++lane) {
            x[lane] = rng.uniform<float>();
            n[lane] = lane % 4 == 0 ? 0.0f : 2000.0f * rng.uniform<float>();
        }
        if (i == 0) x[1] = 0.0f;
        PolynomialPow<3, 5>::pow(Batch::load_aligned(x), Batch::load_aligned(n)).store_aligned(out);
        for (std::size_t lane = 0; lane < Batch::size; ++lane) {
            float scalar = PolynomialPow<3, 5>::pow(x[lane], n[lane]);
            ASSERT_EQ(std::bit_cast<std::uint32_t>(out[lane]), std::bit_cast<std::uint32_t>(scalar))
                << "x=" << x[lane] << " n=" << n[lane] << " batch " << out[lane] << " scalar " << scalar;
        }
    }
}

template <template <typename> class M>
void expectBatchEqualsScalar() {
    const ParameterSet values = ParameterSet::defaults(M<double>::schema());
    const M<Batch> batchModel = M<Batch>::fromParameters(values);
    const M<float> scalarModel = M<float>::fromParameters(values);
    alignas(64) float v[6][Batch::size], out[Batch::size];
    for (std::uint64_t i = 0; i < 5000; ++i) {
        for (std::size_t lane = 0; lane < Batch::size; ++lane) {
            CounterRng rng(22, i * Batch::size + lane);
            Vec3<double> a = sampleUniformHemisphere(rng.uniform2<double>());
            Vec3<double> b = sampleUniformHemisphere(rng.uniform2<double>());
            double c[6] = {a.x, a.y, a.z, b.x, b.y, rng.uniform<double>() < 0.1 ? -b.z : b.z};
            for (int k = 0; k < 6; ++k) v[k][lane] = float(c[k]);
        }
        DirectionArrays<float> wi{v[0], v[1], v[2]}, wo{v[3], v[4], v[5]};
        evalGreenBatch<Batch>(batchModel, wi, wo, out, Batch::size);
        for (std::size_t lane = 0; lane < Batch::size; ++lane) {
            float scalar = scalarModel.eval({v[0][lane], v[1][lane], v[2][lane]}, {v[3][lane], v[4][lane], v[5][lane]}).g;
            ASSERT_EQ(std::bit_cast<std::uint32_t>(out[lane]), std::bit_cast<std::uint32_t>(scalar))
                << M<double>::info().name << ": batch " << out[lane] << " scalar " << scalar;
        }
    }
}

TEST(Simd, LambertBatchEqualsScalar) { expectBatchEqualsScalar<Lambert>(); }
TEST(Simd, PhongNormalizedPolyPowBatchEqualsScalar) { expectBatchEqualsScalar<PhongNormalizedPolyPow35>(); }
TEST(Simd, BlinnPhongNormalizedPolyPowBatchEqualsScalar) { expectBatchEqualsScalar<BlinnPhongNormalizedPolyPow35>(); }
TEST(Simd, BlinnPhongPolyPow47BatchEqualsScalar) { expectBatchEqualsScalar<BlinnPhongNormalizedPolyPow47>(); }
TEST(Simd, GgxSchlickBatchEqualsScalar) { expectBatchEqualsScalar<CookTorranceGgxSmithCorrelatedSchlick>(); }
TEST(Simd, GgxDielectricBatchEqualsScalar) { expectBatchEqualsScalar<CookTorranceGgxSmithCorrelatedDielectric>(); }
TEST(Simd, GgxConductorBatchEqualsScalar) { expectBatchEqualsScalar<CookTorranceGgxSmithCorrelatedConductor>(); }
TEST(Simd, GgxSeparableBatchEqualsScalar) { expectBatchEqualsScalar<CookTorranceGgxSmithSeparableSchlick>(); }

}  // namespace
}  // namespace shadecheck
