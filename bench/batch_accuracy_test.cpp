// The documented maximum error of each batch (SIMD) evaluation against the long double
// evaluation of the same model, over the grazing-angle grid of bench/batch_accuracy.h, at the
// models' default parameters, for every ISA's kernel in one executable (an ISA this CPU lacks is
// skipped, saying so); the bounds hold for every ISA, since the batch path rounds each operation
// as the scalar float path does.
#include "bench/batch_accuracy.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <string>

#include "models/batch_models.h"
#include "models/isa_test_support.h"
#include "models/registry.h"

namespace shadecheck {
namespace {

// One float ulp relative to a value in [1, 2): 2^-23. A rounding costs at most half of it.
constexpr double kUlp = std::numeric_limits<float>::epsilon();

// Documented bounds, relative to the reference, derived by counting roundings (each ≤ ½ ulp,
// times the power with which that intermediate enters f):
//  - Lambert: f = kd·(1/π): kd and 1/π rounded to float and one product: 3 roundings.
constexpr double kLambertBound = 1.5 * kUlp;
//  - GGX Cook-Torrance: about 30 rounded operations from the directions to f (sum, |sum|, h,
//    s = h.x² + h.y² + α²h.z², D = α²/(πs²), and for Smith the visibility G/(4 cosθi cosθo) =
//    ½/(ri μo + ro μi) or 1/((ri + μi)(ro + μo)) with r = √(μ² + α² sin²θ), a sum of positive
//    terms; 20 roundings there before the rewrite of masking.h, 10 now), s entering squared:
//    ≤ 30 ulp; Schlick adds 5 roundings; the exact dielectric and conductor forms
//    about 15 (each term well conditioned for cosθd ∈ [0, 1], η ≥ 1, k ≥ 0): ≤ 40 ulp. The
//    bounds leave a factor 2 for the terms not counted: 64 and 96 ulp. A cancellation (e.g. Λ
//    as (√(1 + α²tan²θ) − 1)/2 at grazing angles) costs thousands of ulps and fails them.
constexpr double kGgxSchlickBound = 64 * kUlp;
constexpr double kGgxExactFresnelBound = 96 * kUlp;
//  - Blinn-Phong normalized, f = ks (ke+8)/(8π) (cos²θH)^(ke/2) with ke = 32 (n = ke/2 = 16):
//    cos²θH carries ≤ 4 roundings (2 ulp), multiplied by n in the power: 32 ulp, and the
//    normalization 3 more roundings. A float pow computes
//    2^y with y = n·log2 cos²θH, |y| ≤ 100 where f ≥ 2^-100; an error of a few ulps of |y|
//    is a relative error of ln2·|y| times that: 3·ln2·100 ≈ 208 ulp. With a factor 1.2 for the
//    terms not counted, 288 ulp, for xsimd::pow and the polynomial pow alike; the polynomial pow adds its approximation error
//    PolynomialPow::errorBound(16) (models/pow.h).
constexpr double kBlinnPhongRoundingBound = 288 * kUlp;
constexpr double kBlinnPhongExponent = 16;  // ke/2 at the default ke = 32

template <template <typename> class M>
std::string nameOf() {
    return M<double>::info().name;
}

class BatchAccuracy : public testing::OnEachIsa {
protected:
    void expectWithin(const std::string& name, double bound) {
        const ParameterSet values = ParameterSet::defaults(findModel(name)->schema);
        const BatchEvaluator batch(name, values, GetParam());
        const BatchError e = measureBatchError(batch, name, values);
        EXPECT_GT(e.compared, 1000u) << name << ": the grid must reach the lobe's non-negligible values";
        EXPECT_LE(e.maxRelative, bound) << name << ": " << e.maxUlps << " ulps at wi=" << e.worstWi
                                        << " wo=" << e.worstWo << ": batch " << e.worstValue << ", long double "
                                        << e.worstReference << " (" << batch.arch() << ", lanes " << batch.lanes() << ")";
        // Where the reference is below 2^-100 the batch may flush to zero, but not return more.
        EXPECT_LE(e.maxAbsoluteBelow, kSmallestComparedValue) << name;
        std::printf("%-8s %-55s max rel %.3g (%.1f ulp), bound %.3g, %zu points\n", std::string(isaName(batch.isa())).c_str(),
                    name.c_str(), e.maxRelative, e.maxUlps, bound, e.compared);
    }
};

TEST_P(BatchAccuracy, Lambert) { expectWithin(nameOf<Lambert>(), kLambertBound); }
TEST_P(BatchAccuracy, GgxSmithCorrelatedSchlick) { expectWithin(nameOf<CookTorranceGgxSmithCorrelatedSchlick>(), kGgxSchlickBound); }
TEST_P(BatchAccuracy, GgxSmithCorrelatedDielectric) {
    expectWithin(nameOf<CookTorranceGgxSmithCorrelatedDielectric>(), kGgxExactFresnelBound);
}
TEST_P(BatchAccuracy, GgxSmithCorrelatedConductor) {
    expectWithin(nameOf<CookTorranceGgxSmithCorrelatedConductor>(), kGgxExactFresnelBound);
}
TEST_P(BatchAccuracy, GgxSmithSeparableSchlick) { expectWithin(nameOf<CookTorranceGgxSmithSeparableSchlick>(), kGgxSchlickBound); }
TEST_P(BatchAccuracy, GgxVCavitySchlick) { expectWithin(nameOf<CookTorranceGgxVCavitySchlick>(), kGgxSchlickBound); }
TEST_P(BatchAccuracy, BlinnPhongNormalizedLibraryPow) { expectWithin(nameOf<BlinnPhongNormalized>(), kBlinnPhongRoundingBound); }
TEST_P(BatchAccuracy, BlinnPhongNormalizedPolyPow24) {
    expectWithin(nameOf<BlinnPhongNormalizedPolyPow24>(), PolynomialPow<2, 4>::errorBound(kBlinnPhongExponent) + kBlinnPhongRoundingBound);
}
TEST_P(BatchAccuracy, BlinnPhongNormalizedPolyPow35) {
    expectWithin(nameOf<BlinnPhongNormalizedPolyPow35>(), PolynomialPow<3, 5>::errorBound(kBlinnPhongExponent) + kBlinnPhongRoundingBound);
}
TEST_P(BatchAccuracy, BlinnPhongNormalizedPolyPow47) {
    expectWithin(nameOf<BlinnPhongNormalizedPolyPow47>(), PolynomialPow<4, 7>::errorBound(kBlinnPhongExponent) + kBlinnPhongRoundingBound);
}

INSTANTIATE_TEST_SUITE_P(EveryIsa, BatchAccuracy, ::testing::ValuesIn(kKernelIsas), testing::isaTestName);

}  // namespace
}  // namespace shadecheck
