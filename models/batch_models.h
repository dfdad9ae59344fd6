// The built-in models with batch (SIMD) kernels: one list, which the per-ISA kernels
// (batch_kernels.cpp) and their scalar references (batch_eval.cpp) both expand.
#pragma once

#include "models/blinn_phong.h"
#include "models/cook_torrance.h"
#include "models/lambert.h"
#include "models/phong.h"

namespace shadecheck::batch {

template <template <typename> class... M>
struct ModelList {};

using BatchModels = ModelList<Lambert, Phong, PhongNormalized, PhongNormalizedPolyPow35, BlinnPhong, BlinnPhongNormalized,
                              BlinnPhongNormalizedPolyPow24, BlinnPhongNormalizedPolyPow35,
                              BlinnPhongNormalizedPolyPow47, CookTorranceGgxSmithCorrelatedSchlick,
                              CookTorranceGgxSmithCorrelatedDielectric, CookTorranceGgxSmithCorrelatedConductor,
                              CookTorranceGgxSmithSeparableSchlick, CookTorranceGgxVCavitySchlick>;

// Whether a model calls the library pow (std::pow for scalars, xsimd::pow for batches: two
// libraries, two roundings).
template <typename Model>
inline constexpr bool kCallsLibraryPow = false;
template <typename T, LobeForm Form>
inline constexpr bool kCallsLibraryPow<PhongModel<T, Form, LibraryPow>> = true;
template <typename T, LobeForm Form>
inline constexpr bool kCallsLibraryPow<BlinnPhongModel<T, Form, LibraryPow>> = true;

}  // namespace shadecheck::batch
