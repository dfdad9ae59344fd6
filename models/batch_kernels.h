// The table each per-ISA build of models/batch_kernels.cpp defines: for every model with a batch
// instantiation, how to make it from parameters and evaluate it. It names no SIMD type, so the
// dispatcher (models/batch_eval.cpp), built for the baseline ISA, reaches every ISA's kernels
// through plain function pointers and calls them only on a CPU that has the ISA. Internal.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "models/direction_arrays.h"
#include "models/isa.h"
#include "models/parameters.h"

namespace shadecheck::batch {

struct Kernel {
    std::string model;  // registry name
    void* (*make)(const ParameterSet& values);  // the batch model, on the heap
    void (*destroy)(void* model);
    void (*evalGreen)(const void* model, DirectionArrays<float> wi, DirectionArrays<float> wo, float* out, std::size_t n);
    void (*evalRgb)(const void* model, DirectionArrays<float> wi, DirectionArrays<float> wo, ChannelArrays<float> out,
                    std::size_t n);
};

struct KernelTable {
    Isa isa;
    std::string_view arch;  // xsimd's name of the instruction set
    int lanes;
    std::span<const Kernel> kernels;
    // PolynomialPow<3, 5>::pow(x[k], n[k]) into out[k], count a multiple of lanes, arrays aligned
    // to 64 bytes: the polynomial pow alone, for the bit-identity test at its edges.
    void (*polynomialPow35)(const float* x, const float* n, float* out, std::size_t count);
};

// Defined by the translation unit built for `isa` (one object library per ISA in kKernelIsas).
template <Isa isa>
const KernelTable& kernelTable();

}  // namespace shadecheck::batch
