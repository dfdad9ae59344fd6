// The sampling validator for a sampler known by its samples only (a BRDF Explorer isFunc): each
// cell's importance-sampled reflectance against its quadrature (validators/sampling.h). Correct
// samplers (the built-in ones, seen through their samples alone) pass about as often as the
// significance level says; a sampler whose reported density is off, or that misses part of the
// lobe, fails.
#include <gtest/gtest.h>

#include <functional>
#include <iostream>
#include <limits>

#include "models/registry.h"
#include "models/rng.h"
#include "validators/sampling.h"
#include "validators/statistics.h"

namespace shadecheck {
namespace {

// A built-in model seen as a samples-only sampler: pdf(wi, wo) is NaN; each sample's reported
// density may be changed by `density` (its weight recomputed from it) or the sample dropped by
// `keep`.
struct SamplesOnly final : ModelDecorator {
    std::function<double(const BrdfSample<double>&, const Vec3<double>& wo)> density;
    std::function<bool(const Vec3<double>& wi)> keep;

    explicit SamplesOnly(ModelHandle m) : ModelDecorator(std::move(m)) { info.samplerDensity = SamplerDensity::AtSamplesOnly; }
    double pdf(const Vec3<double>&, const Vec3<double>&) const override { return std::numeric_limits<double>::quiet_NaN(); }
    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u, double uLobe) const override {
        std::optional<BrdfSample<double>> s = inner.sample(wo, u, uLobe);
        if (!s) return s;
        if (keep && !keep(s->wi)) return std::nullopt;
        if (density) return makeSample(s->wi, s->f, density(*s, wo), s->lobe);
        return s;
    }
};

ModelHandle typical(const char* model) {
    const ModelEntry* entry = findModel(model);
    EXPECT_NE(entry, nullptr) << model;
    return entry->create(entry->findPreset("typical")->values);
}

ValidationResult judged(std::shared_ptr<SamplesOnly> backend, std::uint64_t seed, bool strict) {
    ValidatorConfig config;
    config.seed = seed;
    config.strict = strict;
    return validateSampling(ModelHandle(std::move(backend)), config);
}

constexpr const char* kModels[] = {"lambert", "phong-normalized", "cook-torrance-ggx-smith-correlated-schlick"};

TEST(SamplesOnlySampling, CorrectSamplersPassTheStrictTest) {
    for (const char* model : kModels) {
        const ValidationResult r = judged(std::make_shared<SamplesOnly>(typical(model)), 7, true);
        EXPECT_TRUE(r.holds) << model << ": " << r.figure << "\n" << r.notes[1] << "\n" << r.notes[2];
        EXPECT_EQ(r.figureName.rfind("min p-value over incidences (reflectance", 0), 0u);
    }
}

// The reported density 10 % too high everywhere: every weight 10 % low.
TEST(SamplesOnlySampling, ADensityOffByTenPercentFails) {
    for (const char* model : kModels) {
        auto backend = std::make_shared<SamplesOnly>(typical(model));
        backend->density = [](const BrdfSample<double>& s, const Vec3<double>&) { return 1.1 * s.pdf; };
        const ValidationResult r = judged(backend, 7, true);
        EXPECT_FALSE(r.holds) << model;
        EXPECT_TRUE(r.statisticalFailure) << model;
    }
}

// The microfacet sampler's density without the reflection Jacobian 1/(4 wo·h): right at one
// angle, wrong in shape.
TEST(SamplesOnlySampling, AGgxDensityWithoutTheJacobianFails) {
    auto backend = std::make_shared<SamplesOnly>(typical("cook-torrance-ggx-smith-correlated-schlick"));
    backend->density = [](const BrdfSample<double>& s, const Vec3<double>& wo) {
        const Vec3<double> h = normalize(s.wi + wo);
        return s.pdf * 4.0 * dot(wo, h);
    };
    EXPECT_FALSE(judged(backend, 7, true).holds);
}

// A sampler that never draws a direction with y < 0 (half the lobe) reports a correct density
// for what it draws, and still estimates half the reflectance.
TEST(SamplesOnlySampling, ASamplerThatMissesHalfTheLobeFails) {
    auto backend = std::make_shared<SamplesOnly>(typical("lambert"));
    backend->keep = [](const Vec3<double>& wi) { return wi.y >= 0.0; };
    const ValidationResult r = judged(backend, 7, false);
    EXPECT_FALSE(r.holds);
}

// The false-alarm rate: over kSeeds seeds of the quick tier's loose test (2e4 samples, 4×16
// cells), the family-wise test at 0.01 rejects a correct sampler about 1 time in 100 or less (its
// tests are correlated, which makes the Šidák correction conservative); the bound is the count a
// true rate of 0.01 exceeds with probability below 0.1 %. At 0.1 likewise.
TEST(SamplesOnlySampling, CorrectSamplersAreRejectedNoMoreOftenThanTheLevelSays) {
    constexpr int kSeeds = 100;
    for (const char* model : kModels) {
        int rejectedAt001 = 0, rejectedAt01 = 0;
        for (int s = 0; s < kSeeds; ++s) {
            const ValidationResult r =
                judged(std::make_shared<SamplesOnly>(typical(model)), hashCombine(hashString("samples-only"), s), false);
            rejectedAt001 += !r.holds;
            rejectedAt01 += r.figure < sidakLevel(0.1, 2);
        }
        std::cout << model << ": rejections at 0.01: " << rejectedAt001 << "/" << kSeeds << ", at 0.1: " << rejectedAt01
                  << "/" << kSeeds << "\n";
        EXPECT_LE(rejectedAt001, binomialUpperCount(kSeeds, 0.01, 0.001)) << model;
        EXPECT_LE(rejectedAt01, binomialUpperCount(kSeeds, 0.1, 0.001)) << model;
    }
}

}  // namespace
}  // namespace shadecheck
