// The batch kernels of models/batch_kernels.h for the instruction set this translation unit is
// built for (shadecheck_add_isa_kernels builds it once per ISA, with -fno-weak, so the scalar
// inline functions compiled here stay private to this object).
#include "models/batch_kernels.h"

#include <array>

#include "models/batch_models.h"
#include "models/simd.h"

namespace shadecheck::batch {
namespace {

using Arch = xsimd::default_arch;
using Batch = xsimd::batch<float, Arch>;

constexpr Isa kThisIsa = isaOfArch<Arch>();

template <template <typename> class M>
Kernel kernel() {
    return {
        M<double>::info().name,
        [](const ParameterSet& values) -> void* { return new M<Batch>(M<Batch>::fromParameters(values)); },
        [](void* model) { delete static_cast<M<Batch>*>(model); },
        [](const void* model, DirectionArrays<float> wi, DirectionArrays<float> wo, float* out, std::size_t n) {
            evalGreenBatch<Batch>(*static_cast<const M<Batch>*>(model), wi, wo, out, n);
        },
        [](const void* model, DirectionArrays<float> wi, DirectionArrays<float> wo, ChannelArrays<float> out, std::size_t n) {
            evalRgbBatch<Batch>(*static_cast<const M<Batch>*>(model), wi, wo, out, n);
        },
    };
}

template <template <typename> class... M>
std::array<Kernel, sizeof...(M)> kernelsOf(ModelList<M...>) {
    return {kernel<M>()...};
}

void polynomialPow35(const float* x, const float* n, float* out, std::size_t count) {
    for (std::size_t i = 0; i < count; i += Batch::size)
        PolynomialPow<3, 5>::pow(Batch::load_aligned(x + i), Batch::load_aligned(n + i)).store_aligned(out + i);
}

}  // namespace

template <>
const KernelTable& kernelTable<kThisIsa>() {
    static const auto kernels = kernelsOf(BatchModels{});
    static const KernelTable table{kThisIsa, Arch::name(), int(Batch::size), kernels, polynomialPow35};
    return table;
}

}  // namespace shadecheck::batch
