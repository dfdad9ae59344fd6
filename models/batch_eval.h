// Batch evaluation of the built-in models with explicit SIMD (the one formula of each model
// instantiated with xsimd batches), with a kernel per instruction set in one binary, chosen at run
// time from the CPU or SHADECHECK_ISA: what the batch benchmarks time and the SIMD tests check
// against the scalar path.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "models/direction_arrays.h"
#include "models/isa.h"
#include "models/parameters.h"
#include "models/vec.h"

namespace shadecheck {

// The built-in models that have batch kernels, by registry name.
std::vector<std::string> batchModelNames();

// The same model's green channel from its scalar instantiation at float, the reference a batch
// kernel equals to the bit (except where the batch calls xsimd::pow and the scalar std::pow), and
// at long double, for the batch path's error. Throw as BatchEvaluator's constructor does.
using FloatGreen = std::function<float(const Vec3<float>& wi, const Vec3<float>& wo)>;
using LongDoubleGreen = std::function<long double(const Vec3<long double>& wi, const Vec3<long double>& wo)>;
FloatGreen scalarFloatGreen(std::string_view model, const ParameterSet& values);
LongDoubleGreen scalarLongDoubleGreen(std::string_view model, const ParameterSet& values);

// Whether the model's batch calls xsimd::pow where its scalar calls std::pow (two libraries, two
// roundings: not equal to the bit).
bool batchCallsLibraryPow(std::string_view model);

// One model with fixed parameters, ready to evaluate on one ISA's kernel. Copies share the model.
class BatchEvaluator {
public:
    // Throws std::invalid_argument for a model without batch kernels or bad parameters (the
    // registry's checks), IsaError when the CPU lacks `isa`.
    BatchEvaluator(std::string_view model, const ParameterSet& values, Isa isa = selectedIsa());

    // The green channel of f(wi[k], wo[k]) into out[k] for k < n: n a multiple of lanes(), every
    // array aligned to 64 bytes.
    void evalGreen(DirectionArrays<float> wi, DirectionArrays<float> wo, float* out, std::size_t n) const {
        eval_(model_.get(), wi, wo, out, n);
    }
    // All three channels of f(wi[k], wo[k]), under the same conditions.
    void evalRgb(DirectionArrays<float> wi, DirectionArrays<float> wo, ChannelArrays<float> out, std::size_t n) const {
        evalRgb_(model_.get(), wi, wo, out, n);
    }

    Isa isa() const { return isa_; }  // the kernel's ISA (kernelIsa of the one asked for)
    int lanes() const { return lanes_; }
    std::string_view arch() const { return arch_; }  // xsimd's name for it ("avx512bw", "fma3<avx2>")

private:
    using Eval = void (*)(const void*, DirectionArrays<float>, DirectionArrays<float>, float*, std::size_t);
    std::shared_ptr<const void> model_;
    using EvalRgb = void (*)(const void*, DirectionArrays<float>, DirectionArrays<float>, ChannelArrays<float>, std::size_t);
    Eval eval_ = nullptr;
    EvalRgb evalRgb_ = nullptr;
    Isa isa_ = Isa::Sse2;
    int lanes_ = 0;
    std::string_view arch_;
};

// PolynomialPow<3, 5>::pow (models/pow.h) lane by lane on `isa`'s kernel: count a multiple of 16,
// arrays aligned to 64 bytes. Throws IsaError when the CPU lacks `isa`.
void batchPolynomialPow35(Isa isa, const float* x, const float* n, float* out, std::size_t count);

}  // namespace shadecheck
