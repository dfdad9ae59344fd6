// Every ISA's batch kernel computes the same formula as the scalar float instantiation: with the
// same operation order and correctly rounded +, ×, ÷, √ and fma in both, the results agree to the
// bit. One executable holds every ISA's kernels (models/batch_eval.h); each ISA this CPU lacks is
// skipped, saying so.
#include "models/batch_eval.h"

#include <gtest/gtest.h>
#include <xsimd/memory/xsimd_aligned_allocator.hpp>
#include <xsimd/xsimd.hpp>

#include <bit>

#include "models/isa_test_support.h"
#include "models/pow.h"
#include "models/registry.h"
#include "models/rng.h"
#include "models/scalar.h"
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

// powSharedExponent on batches of the baseline ISA: with a whole exponent n shared by every lane it
// squares repeatedly, within (n − 1)·2⁻⁵³ of the exact power (each squaring doubles the relative
// error so far, each product adds one rounding) and so within that plus glibc pow's 1 ulp
// (2⁻⁵²) of std::pow; it does take that path (some results differ from xsimd's pow); and a
// fractional exponent, or exponents that differ between lanes, give xsimd's pow to the bit.
TEST(PowSharedExponent, SquaresForAWholeSharedExponentAndIsPowOtherwise) {
    using Batch = xsimd::batch<double>;
    constexpr std::size_t kLanes = Batch::size;
    int differsFromXsimd = 0;
    for (unsigned n = 0; n <= 1024; ++n) {
        for (std::uint64_t i = 0; i < 8; ++i) {
            alignas(64) double x[kLanes], got[kLanes];
            for (std::size_t k = 0; k < kLanes; ++k)
                x[k] = 1e-3 + (1 - 1e-3) * CounterRng(31, i * kLanes + k).uniform<double>();
            const Batch base = Batch::load_aligned(x), exponent = Batch(double(n));
            powSharedExponent(base, exponent).store_aligned(got);
            alignas(64) double viaXsimd[kLanes];
            xsimd::pow(base, exponent).store_aligned(viaXsimd);
            for (std::size_t k = 0; k < kLanes; ++k) {
                const double exact = std::pow(x[k], double(n));
                if (exact < 1e-290) continue;  // subnormal results lose relative precision in both
                EXPECT_LE(std::abs(got[k] - exact) / exact, (n > 0 ? n - 1 : 0) * 0x1p-53 + 0x1p-52)
                    << "x=" << x[k] << " n=" << n;
                differsFromXsimd += got[k] != viaXsimd[k];
            }
        }
    }
    EXPECT_GT(differsFromXsimd, 100);
    alignas(64) double x[kLanes], exponents[kLanes], got[kLanes], expected[kLanes];
    for (std::size_t k = 0; k < kLanes; ++k) x[k] = 0.3 + 0.1 * double(k), exponents[k] = 20.0 + double(k);
    const Batch base = Batch::load_aligned(x);
    for (const Batch exponent : {Batch(33.5), Batch::load_aligned(exponents), Batch(2000.0)}) {
        powSharedExponent(base, exponent).store_aligned(got);
        xsimd::pow(base, exponent).store_aligned(expected);
        for (std::size_t k = 0; k < kLanes; ++k)
            EXPECT_EQ(std::bit_cast<std::uint64_t>(got[k]), std::bit_cast<std::uint64_t>(expected[k])) << "lane " << k;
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
