// The batch kernels of bench/trade_simd_kernels.h for the instruction set this translation unit is
// compiled for (bench/CMakeLists.txt builds it twice: AVX2 and AVX-512). Only
// batch-typed code is instantiated here, so no scalar inline function compiled for a wider ISA can
// be picked by the linker for the rest of the program (models/simd.h).
#include "bench/trade_simd_kernels.h"

#include "models/blinn_phong.h"
#include "models/simd.h"

namespace shadecheck::trade {
namespace {

using Batch = xsimd::batch<float>;

constexpr SimdIsa kThisIsa = static_cast<SimdIsa>(Batch::size);

template <typename Pow>
void evalBlinnPhong(const BlinnPhongParameters& p, const SoaView<float>& in, float* out, std::size_t n) {
    const BlinnPhongModel<Batch, LobeForm::Normalized, Pow> model{Rgb<Batch>(Batch(p.ks)), Batch(p.ke)};
    evalGreenBatch<Batch>(model, DirectionArrays<float>{in.wix, in.wiy, in.wiz},
                          DirectionArrays<float>{in.wox, in.woy, in.woz}, out, n);
}

}  // namespace

template <>
BatchKernels batchKernels<kThisIsa>() {
    return {xsimd::default_arch::name(), static_cast<int>(Batch::size), evalBlinnPhong<LibraryPow>,
            evalBlinnPhong<PolynomialPow<2, 4>>, evalBlinnPhong<PolynomialPow<3, 5>>,
            evalBlinnPhong<PolynomialPow<4, 7>>};
}

}  // namespace shadecheck::trade
