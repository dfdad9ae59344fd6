// Batch (structure-of-arrays) evaluation of each model with explicit SIMD: the same model
// formula instantiated with xsimd::batch<float>. Built once per instruction set (see
// bench/CMakeLists.txt); the binary's name says which, and it refuses to run on a CPU without it.
//
// Each benchmark runs at three sizes (the argument, in direction pairs): 1024 pairs (28 KiB of
// inputs and output, resident in L1), 16384 (448 KiB, in L2) and 2^22 (112 MiB, streamed from
// memory). Denormals are flushed (MXCSR FTZ and DAZ, set in main and stated in the JSON
// context). After timing, each benchmark checks its output against the scalar float
// instantiation (counters bitMismatchesVsScalar, maxRelErrVsScalar) and reports the error of the
// batch path against long double over the grazing-angle grid of bench/batch_accuracy.h
// (maxRelErrVsLongDouble, maxUlpsVsLongDouble).
#include <benchmark/benchmark.h>
#include <xmmintrin.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bench/batch_accuracy.h"
#include "models/blinn_phong.h"
#include "models/cook_torrance.h"
#include "models/lambert.h"
#include "models/phong.h"
#include "models/rng.h"
#include "models/simd.h"
#include "models/warps.h"

namespace shadecheck {
namespace {

using Batch = xsimd::batch<float>;
using AlignedFloats = std::vector<float, xsimd::aligned_allocator<float, 64>>;

constexpr std::int64_t kL1Pairs = 1024;
constexpr std::int64_t kL2Pairs = 16384;
constexpr std::int64_t kStreamedPairs = std::int64_t(1) << 22;

// Seven arrays (wi, wo, out) in one 64-byte-aligned allocation. Array j starts j·320 bytes
// further past a 4 KiB boundary than array 0 does, so no two of them alias modulo 4 KiB
// (performance-notes.md: 4K aliasing made a trivial loop 2.8× slower).
class SoaPairs {
public:
    explicit SoaPairs(std::size_t n) : n_(n), stride_(n + 16 * 5 + (4096 - (n * 4) % 4096) % 4096 / 4), storage_(7 * stride_) {
        for (std::size_t i = 0; i < n; ++i) {
            CounterRng rng(0x50a, i);
            Vec3<double> a = sampleUniformHemisphere(rng.uniform2<double>());
            Vec3<double> b = sampleUniformHemisphere(rng.uniform2<double>());
            const double v[6] = {a.x, a.y, a.z, b.x, b.y, b.z};
            for (std::size_t j = 0; j < 6; ++j) array(j)[i] = float(v[j]);
        }
    }
    std::size_t size() const { return n_; }
    DirectionArrays<float> wi() const { return {array(0), array(1), array(2)}; }
    DirectionArrays<float> wo() const { return {array(3), array(4), array(5)}; }
    float* out() const { return array(6); }

private:
    float* array(std::size_t j) const { return const_cast<float*>(storage_.data()) + j * stride_; }
    std::size_t n_, stride_;
    AlignedFloats storage_;
};

// One input set per size, built on first use and shared by every benchmark (read-only inputs; the
// output array is overwritten by each benchmark).
SoaPairs& pairsOf(std::int64_t n) {
    static SoaPairs l1(kL1Pairs), l2(kL2Pairs), streamed(kStreamedPairs);
    return n == kL1Pairs ? l1 : (n == kL2Pairs ? l2 : streamed);
}

template <template <typename> class M>
void evalBatch(benchmark::State& state) {
    SoaPairs& p = pairsOf(state.range(0));
    const std::size_t n = p.size();
    const ParameterSet values = ParameterSet::defaults(M<double>::schema());
    const M<Batch> model = M<Batch>::fromParameters(values);
    for (auto _ : state) {
        evalGreenBatch<Batch>(model, p.wi(), p.wo(), p.out(), n);
        benchmark::ClobberMemory();
    }
    // Check the result is the right number: the batch against the scalar float instantiation (the
    // same formula, rounded alike: equal to the bit unless the model calls a library function
    // whose batch version rounds differently, e.g. xsimd::pow). Every pair below 2^16, a stride
    // of 61 above.
    const M<float> scalar = M<float>::fromParameters(values);
    const DirectionArrays<float> wi = p.wi(), wo = p.wo();
    double worst = 0, mismatches = 0;
    for (std::size_t i = 0; i < n; i += n <= 65536 ? 1 : 61) {
        float ref = scalar.eval({wi.x[i], wi.y[i], wi.z[i]}, {wo.x[i], wo.y[i], wo.z[i]}).g;
        float got = p.out()[i];
        if (std::bit_cast<std::uint32_t>(got) != std::bit_cast<std::uint32_t>(ref)) ++mismatches;
        worst = std::max(worst, double(std::abs(got - ref)) / std::max(1e-30, double(std::abs(ref))));
        if (!std::isfinite(got)) worst = std::numeric_limits<double>::infinity();
    }
    const BatchError error = measureBatchError<Batch, M>(values);
    state.counters["bitMismatchesVsScalar"] = mismatches;
    state.counters["maxRelErrVsScalar"] = worst;
    state.counters["maxRelErrVsLongDouble"] = error.maxRelative;
    state.counters["maxUlpsVsLongDouble"] = error.maxUlps;
    state.counters["lanes"] = double(Batch::size);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}

void sizes(benchmark::internal::Benchmark* b) { b->Arg(kL1Pairs)->Arg(kL2Pairs)->Arg(kStreamedPairs); }

BENCHMARK_TEMPLATE(evalBatch, Lambert)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, Phong)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, PhongNormalized)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, PhongNormalizedPolyPow35)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, BlinnPhong)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, BlinnPhongNormalized)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, BlinnPhongNormalizedPolyPow24)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, BlinnPhongNormalizedPolyPow35)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, BlinnPhongNormalizedPolyPow47)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, CookTorranceGgxSmithCorrelatedSchlick)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, CookTorranceGgxSmithCorrelatedDielectric)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, CookTorranceGgxSmithCorrelatedConductor)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, CookTorranceGgxSmithSeparableSchlick)->Apply(sizes);
BENCHMARK_TEMPLATE(evalBatch, CookTorranceGgxVCavitySchlick)->Apply(sizes);

}  // namespace
}  // namespace shadecheck

int main(int argc, char** argv) {
    if (xsimd::available_architectures().best < xsimd::default_arch::version()) {
        std::fprintf(stderr, "this benchmark is built for %s, which this CPU lacks\n", xsimd::default_arch::name());
        return 2;
    }
    // Flush-to-zero and denormals-are-zero: denormal lobe values would time microcode assists
    // (performance-notes.md), not shading.
    _mm_setcsr(_mm_getcsr() | _MM_FLUSH_ZERO_ON | 0x0040u /* DAZ */);
    benchmark::AddCustomContext("simd_arch", xsimd::default_arch::name());
    benchmark::AddCustomContext("denormals", "flushed: MXCSR FTZ and DAZ");
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
