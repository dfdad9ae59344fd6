// Every ISA's batch kernel computes the same formula as the scalar float instantiation: with the
// same operation order and correctly rounded +, ×, ÷, √ and fma in both, the results agree to the
// bit. One executable holds every ISA's kernels (models/batch_eval.h); each ISA this CPU lacks is
// skipped, saying so.
#include "models/batch_eval.h"

#include <gtest/gtest.h>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include <bit>

#include "models/pow.h"
#include "models/isa_test_support.h"
#include "models/registry.h"
#include "models/rng.h"
#include "models/warps.h"

namespace shadecheck {
namespace {

template <typename T>
using Aligned = std::vector<T, xsimd::aligned_allocator<T, 64>>;

class Simd : public testing::OnEachIsa {};

TEST_P(Simd, PolynomialPowBatchEqualsScalarToTheBit) {
    constexpr std::size_t kCount = 16 * 20000;
    Aligned<float> x(kCount), n(kCount), out(kCount);
    for (std::size_t i = 0; i < kCount; ++i) {
        CounterRng rng(21, i);
        x[i] = i == 1 ? 0.0f : rng.uniform<float>();
        n[i] = i % 4 == 0 ? 0.0f : 2000.0f * rng.uniform<float>();
    }
    batchPolynomialPow35(GetParam(), x.data(), n.data(), out.data(), kCount);
    for (std::size_t i = 0; i < kCount; ++i) {
        const float scalar = PolynomialPow<3, 5>::pow(x[i], n[i]);
        ASSERT_EQ(std::bit_cast<std::uint32_t>(out[i]), std::bit_cast<std::uint32_t>(scalar))
            << isaName(GetParam()) << ": x=" << x[i] << " n=" << n[i] << " batch " << out[i] << " scalar " << scalar;
    }
}

// Random hemisphere pairs, one in ten with wo below the horizon, at the models' defaults.
TEST_P(Simd, EveryModelsBatchEqualsScalarToTheBit) {
    constexpr std::size_t kPairs = 16 * 5000;
    Aligned<float> v[6], out(kPairs);
    for (auto& a : v) a.resize(kPairs);
    for (std::size_t i = 0; i < kPairs; ++i) {
        CounterRng rng(22, i);
        const Vec3<double> a = sampleUniformHemisphere(rng.uniform2<double>());
        const Vec3<double> b = sampleUniformHemisphere(rng.uniform2<double>());
        const double c[6] = {a.x, a.y, a.z, b.x, b.y, rng.uniform<double>() < 0.1 ? -b.z : b.z};
        for (int k = 0; k < 6; ++k) v[k][i] = float(c[k]);
    }
    const DirectionArrays<float> wi{v[0].data(), v[1].data(), v[2].data()}, wo{v[3].data(), v[4].data(), v[5].data()};
    for (const std::string& name : batchModelNames()) {
        // xsimd::pow and std::pow round differently; bench.BatchAccuracy.* bounds those models.
        if (batchCallsLibraryPow(name)) continue;
        const ModelEntry* entry = findModel(name);
        ASSERT_NE(entry, nullptr) << name;
        const ParameterSet values = ParameterSet::defaults(entry->schema);
        const BatchEvaluator batch(name, values, GetParam());
        EXPECT_EQ(batch.isa(), kernelIsa(GetParam()));
        batch.evalGreen(wi, wo, out.data(), kPairs);
        const FloatGreen scalar = scalarFloatGreen(name, values);
        for (std::size_t i = 0; i < kPairs; ++i) {
            const float expected = scalar({wi.x[i], wi.y[i], wi.z[i]}, {wo.x[i], wo.y[i], wo.z[i]});
            ASSERT_EQ(std::bit_cast<std::uint32_t>(out[i]), std::bit_cast<std::uint32_t>(expected))
                << name << " on " << isaName(GetParam()) << " (" << batch.arch() << "), pair " << i << ": batch "
                << out[i] << " scalar " << expected;
        }
    }
}

TEST_P(Simd, KernelWidthFollowsTheIsa) {
    const BatchEvaluator batch("lambert", ParameterSet::defaults(findModel("lambert")->schema), GetParam());
    EXPECT_EQ(batch.lanes(), GetParam() == Isa::Avx512 ? 16 : GetParam() == Isa::Avx2 ? 8 : 4) << batch.arch();
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, Simd, ::testing::ValuesIn(kAllIsas), testing::isaTestName);

TEST(BatchEvaluator, RefusesAnIsaTheCpuLacksAndUnknownModels) {
    const ParameterSet lambert = ParameterSet::defaults(findModel("lambert")->schema);
    for (Isa isa : kAllIsas) {
        if (!cpuSupports(isa)) {
            EXPECT_THROW(BatchEvaluator("lambert", lambert, isa), IsaError) << isaName(isa);
        }
    }
    EXPECT_THROW(BatchEvaluator("no-such-model", lambert, Isa::Sse2), std::invalid_argument);
    EXPECT_THROW(BatchEvaluator("ward", ParameterSet::defaults(findModel("ward")->schema), Isa::Sse2),
                 std::invalid_argument);  // a built-in model without batch kernels
}

}  // namespace
}  // namespace shadecheck
