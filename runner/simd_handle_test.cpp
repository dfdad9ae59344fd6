// The validators' view of a built-in model judged in float32: its batches on each ISA's SIMD
// kernel give, channel by channel, the bits its scalar float instantiation gives one pair at a time.
#include "runner/simd_handle.h"

#include <gtest/gtest.h>

#include <bit>

#include "models/batch_eval.h"
#include "models/isa_test_support.h"
#include "models/rng.h"
#include "models/warps.h"

namespace shadecheck {
namespace {

class SimdHandle : public testing::OnEachIsa {};

// Random pairs over the hemisphere, one in ten with wo below the horizon; 1001 pairs, not a
// multiple of any lane count, so the padded tail is exercised.
std::vector<std::pair<Vec3<double>, Vec3<double>>> randomPairs() {
    std::vector<std::pair<Vec3<double>, Vec3<double>>> pairs;
    for (std::uint64_t i = 0; i < 1001; ++i) {
        CounterRng rng(23, i);
        const Vec3<double> wi = sampleUniformHemisphere(rng.uniform2<double>());
        Vec3<double> wo = sampleUniformHemisphere(rng.uniform2<double>());
        if (rng.uniform<double>() < 0.1) wo.z = -wo.z;
        pairs.emplace_back(wi, wo);
    }
    return pairs;
}

TEST_P(SimdHandle, Float32BatchesEqualTheScalarPathOnEveryPresetOfEveryBatchModel) {
    const auto pairs = randomPairs();
    int models = 0;
    for (const std::string& name : batchModelNames()) {
        if (batchCallsLibraryPow(name)) continue;  // xsimd::pow rounds unlike std::pow
        const ModelEntry* entry = findModel(name);
        ASSERT_NE(entry, nullptr) << name;
        ++models;
        for (const Preset& preset : entry->presets) {
            const ModelHandle scalar = entry->create(preset.values).judgedAt(DeclaredPrecision::Float32);
            const ModelHandle simd = withSimdBatches(*entry, scalar, GetParam());
            EXPECT_EQ(simd.precision(), DeclaredPrecision::Float32);
            const std::vector<Rgb<double>> batch = simd.evalBatch(pairs);
            ASSERT_EQ(batch.size(), pairs.size());
            for (std::size_t k = 0; k < pairs.size(); ++k) {
                const Rgb<double> expected = scalar.eval(pairs[k].first, pairs[k].second);
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(std::bit_cast<std::uint32_t>(float(batch[k][c])), std::bit_cast<std::uint32_t>(float(expected[c])))
                        << name << "/" << preset.name << " on " << isaName(GetParam()) << ", pair " << k << " channel " << c
                        << ": batch " << batch[k][c] << " scalar " << expected[c];
            }
        }
    }
    EXPECT_GE(models, 8);
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, SimdHandle, ::testing::ValuesIn(kAllIsas), testing::isaTestName);

// The wrapper changes float32 batches only: a float64 handle is returned as it was, as is a model
// without a kernel; a wrapped handle judged in float64 again answers with its double instantiation.
TEST(SimdHandleTest, Float64BatchesAndModelsWithoutKernelsAreUnchanged) {
    const auto pairs = randomPairs();
    const ModelEntry* ggx = findModel("cook-torrance-ggx-smith-correlated-schlick");
    ASSERT_NE(ggx, nullptr);
    const ModelHandle plain = ggx->create(ggx->presets.front().values);
    const ModelHandle wrapped = withSimdBatches(*ggx, plain);
    const std::vector<Rgb<double>> a = plain.evalBatch(pairs), b = wrapped.evalBatch(pairs);
    for (std::size_t k = 0; k < pairs.size(); ++k)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(a[k][c], b[k][c]) << k;
    const ModelHandle back = withSimdBatches(*ggx, plain.judgedAt(DeclaredPrecision::Float32)).judgedAt(DeclaredPrecision::Float64);
    EXPECT_EQ(back.precision(), DeclaredPrecision::Float64);
    const std::vector<Rgb<double>> c = back.evalBatch(pairs);
    for (std::size_t k = 0; k < pairs.size(); ++k)
        for (int channel = 0; channel < 3; ++channel) ASSERT_EQ(a[k][channel], c[k][channel]) << k;
    const ModelEntry* mirror = findModel("mirror");
    ASSERT_NE(mirror, nullptr);
    const ModelHandle handle = withSimdBatches(*mirror, mirror->create(mirror->presets.front().values));
    EXPECT_EQ(handle.evalBatch(pairs)[0].g, mirror->create(mirror->presets.front().values).eval(pairs[0].first, pairs[0].second).g);
}

}  // namespace
}  // namespace shadecheck
