// Batch (structure-of-arrays) evaluation of each model with explicit SIMD: the same model
// formula instantiated with xsimd batches, through models/batch_eval.h, which holds a kernel per
// instruction set and chooses at run time. Benchmarks are named batch/<isa>/<model>/<pairs> and
// run for every ISA with kernels that this CPU has (with SHADECHECK_ISA set, that ISA's kernel
// alone); the ISAs skipped are printed on one line, with why, and kept in the JSON context with
// the CPU model, which the regression baselines are keyed by (scripts/bench-compare).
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
#include <iostream>
#include <vector>

#include <cstdlib>
#include <string>

#include "bench/batch_accuracy.h"
#include "io/exit_status.h"
#include "models/batch_eval.h"
#include "models/registry.h"
#include "models/rng.h"
#include "models/warps.h"

namespace shadecheck {
namespace {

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

void evalBatch(benchmark::State& state, Isa isa, const std::string& name) {
    SoaPairs& p = pairsOf(state.range(0));
    const std::size_t n = p.size();
    const ParameterSet values = ParameterSet::defaults(findModel(name)->schema);
    const BatchEvaluator batch(name, values, isa);
    for (auto _ : state) {
        batch.evalGreen(p.wi(), p.wo(), p.out(), n);
        benchmark::ClobberMemory();
    }
    // Check the result is the right number: the batch against the scalar float instantiation (the
    // same formula, rounded alike: equal to the bit unless the model calls a library function
    // whose batch version rounds differently, e.g. xsimd::pow). Every pair below 2^16, a stride
    // of 61 above.
    const FloatGreen scalar = scalarFloatGreen(name, values);
    const DirectionArrays<float> wi = p.wi(), wo = p.wo();
    double worst = 0, mismatches = 0;
    for (std::size_t i = 0; i < n; i += n <= 65536 ? 1 : 61) {
        float ref = scalar({wi.x[i], wi.y[i], wi.z[i]}, {wo.x[i], wo.y[i], wo.z[i]});
        float got = p.out()[i];
        if (std::bit_cast<std::uint32_t>(got) != std::bit_cast<std::uint32_t>(ref)) ++mismatches;
        worst = std::max(worst, double(std::abs(got - ref)) / std::max(1e-30, double(std::abs(ref))));
        if (!std::isfinite(got)) worst = std::numeric_limits<double>::infinity();
    }
    const BatchError error = measureBatchError(batch, name, values);
    state.counters["bitMismatchesVsScalar"] = mismatches;
    state.counters["maxRelErrVsScalar"] = worst;
    state.counters["maxRelErrVsLongDouble"] = error.maxRelative;
    state.counters["maxUlpsVsLongDouble"] = error.maxUlps;
    state.counters["lanes"] = double(batch.lanes());
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
}

void sizes(benchmark::internal::Benchmark* b) { b->Arg(kL1Pairs)->Arg(kL2Pairs)->Arg(kStreamedPairs); }

// The ISAs to time: SHADECHECK_ISA's kernel alone when it names one, else every kernel ISA this
// CPU has. What is left out, with why, goes into `skipped`.
std::vector<Isa> isasToRun(std::string& skipped) {
    const char* requested = std::getenv(kIsaVariable);
    if (requested && *requested && std::string_view(requested) != "native") {
        const Isa isa = kernelIsa(selectedIsa());
        skipped = "every ISA but " + std::string(isaName(isa)) + " (" + kIsaVariable + "=" + requested + ")";
        return {isa};
    }
    std::vector<Isa> isas;
    std::string lacking;
    for (Isa isa : kKernelIsas) {
        if (cpuSupports(isa)) {
            isas.push_back(isa);
            continue;
        }
        if (!lacking.empty()) lacking += ", ";
        lacking += isaName(isa);
    }
    if (!lacking.empty()) skipped = lacking + ": this CPU (" + cpuModel() + ") lacks it";
    return isas;
}

}  // namespace
}  // namespace shadecheck

int main(int argc, char** argv) {
    using namespace shadecheck;
    std::string skipped;
    std::vector<Isa> isas;
    if (const auto refused = exitCodeIfItThrows("shadecheck_bench_batch", std::cerr, [&] { isas = isasToRun(skipped); }))
        return *refused;
    if (!skipped.empty()) std::fprintf(stderr, "shadecheck_bench_batch: skipped %s\n", skipped.c_str());
    for (Isa isa : isas)
        for (const std::string& name : batchModelNames())
            benchmark::RegisterBenchmark(("batch/" + std::string(isaName(isa)) + "/" + name).c_str(), evalBatch, isa, name)
                ->Apply(sizes);
    // Flush-to-zero and denormals-are-zero: denormal lobe values would time microcode assists
    // (performance-notes.md), not shading.
    _mm_setcsr(_mm_getcsr() | _MM_FLUSH_ZERO_ON | 0x0040u /* DAZ */);
    std::string timed;
    for (Isa isa : isas) {
        if (!timed.empty()) timed += ",";
        timed += isaName(isa);
    }
    benchmark::AddCustomContext("simd_isas", timed);
    benchmark::AddCustomContext("simd_skipped", skipped.empty() ? "none" : skipped);
    benchmark::AddCustomContext("cpu_model", cpuModel());
    benchmark::AddCustomContext("denormals", "flushed: MXCSR FTZ and DAZ");
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
