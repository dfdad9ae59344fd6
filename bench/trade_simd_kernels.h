// Batch (SIMD) evaluation kernels for the trade runner's SIMD axis, compiled once per instruction
// set from bench/trade_simd_kernels.cpp. This header names no SIMD type: the caller, built for the
// baseline ISA, reaches each ISA's kernels through plain function pointers, and calls them only
// when the CPU has that ISA (cpuHas).
#pragma once

#include <cstddef>

namespace shadecheck::trade {

// Direction pairs as six arrays (structure of arrays), each aligned to 64 bytes.
template <typename T>
struct SoaView {
    const T *wix, *wiy, *wiz, *wox, *woy, *woz;
};

// The instruction sets the kernels are built for, by float lanes per vector.
enum class SimdIsa { Sse2 = 4, Avx2 = 8, Avx512 = 16 };

bool cpuHas(SimdIsa isa);

// Blinn-Phong normalized (models/blinn_phong.h) at ks (green channel) and ke.
struct BlinnPhongParameters {
    float ks = 0.5f, ke = 32.0f;
};

// Evaluates the green channel of n direction pairs (n a multiple of 16) into out.
using BatchKernel = void (*)(const BlinnPhongParameters&, const SoaView<float>&, float* out, std::size_t n);

struct BatchKernels {
    const char* arch = "";  // xsimd's name of the instruction set
    int lanes = 0;
    BatchKernel libraryPow = nullptr;      // xsimd::pow
    BatchKernel polynomialPow24 = nullptr;  // PolynomialPow<2, 4>
    BatchKernel polynomialPow35 = nullptr;  // PolynomialPow<3, 5>
    BatchKernel polynomialPow47 = nullptr;  // PolynomialPow<4, 7>
};

// Defined by the translation unit built for `isa` (one object library per ISA).
template <SimdIsa isa>
BatchKernels batchKernels();

}  // namespace shadecheck::trade
