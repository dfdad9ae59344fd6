// The validators' own cost: one chi-square sampling test at 10^6 samples (pbrt-v4's 80×160 grid),
// the albedo (energy) sweep, the stability sweep, and the whole quick tier of every built-in model,
// so a user can see what a conformance gate costs per model and in all.
#include <benchmark/benchmark.h>

#include <tbb/parallel_for.h>

#include <atomic>
#include <stdexcept>

#include "models/registry.h"
#include "validators/energy.h"
#include "validators/sampling.h"
#include "validators/stability.h"
#include "validators/suite.h"

namespace shadecheck {
namespace {

constexpr const char* kModel = "cook-torrance-ggx-smith-correlated-schlick";

ModelHandle typicalModel() {
    const ModelEntry* entry = findModel(kModel);
    if (!entry || !entry->findPreset("typical")) throw std::logic_error(std::string(kModel) + " has no typical preset");
    return entry->create(entry->findPreset("typical")->values);
}

void chiSquareAtOneMillionSamples(benchmark::State& state) {
    const ModelHandle model = typicalModel();
    const Vec3<double> wo = normalize(Vec3<double>{0.5, 0.0, 0.8});
    std::uint64_t seed = 1;
    for (auto _ : state) {
        double p = samplingPValue(model, wo, seed++, 1'000'000, 80);
        benchmark::DoNotOptimize(p);
        if (!(p >= 0.0 && p <= 1.0)) state.SkipWithError("the p-value is not a probability");
    }
    state.SetItemsProcessed(state.iterations() * 1'000'000);
}

template <ValidationResult (*Validate)(const ModelHandle&, const ValidatorConfig&)>
void validatorSweep(benchmark::State& state) {
    const ModelHandle model = typicalModel();
    ValidatorConfig config;
    config.tier = state.range(0) == 0 ? Tier::Quick : Tier::Full;
    for (auto _ : state) {
        ValidationResult r = Validate(model, config);
        benchmark::DoNotOptimize(r.figure);
        if (r.verdict != Verdict::Pass) state.SkipWithError(("expected PASS, got " + summaryLine(r)).c_str());
    }
    state.SetLabel(std::string(kModel) + "/typical, " + (config.tier == Tier::Quick ? "quick" : "full") + " tier");
}

// Every case of the quick tier (every built-in model × preset × validator), in parallel on every
// core as `shadecheck validate` runs them.
void wholeQuickTier(benchmark::State& state) {
    const std::vector<SuiteCase> cases = enumerateCases(builtinModels());
    for (auto _ : state) {
        std::atomic<int> unexpected{0};
        tbb::parallel_for(std::size_t(0), cases.size(), [&](std::size_t i) {
            ValidationResult r = runCase(cases[i], Tier::Quick);
            if (r.verdict == Verdict::Fail || r.verdict == Verdict::Error) ++unexpected;
        });
        if (unexpected > 0) state.SkipWithError("a quick-tier case failed");
    }
    state.counters["cases"] = static_cast<double>(cases.size());
}

BENCHMARK(chiSquareAtOneMillionSamples)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(validatorSweep<validateEnergy>)->Name("albedoSweep")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(validatorSweep<validateStability>)->Name("stabilitySweep")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(wholeQuickTier)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace shadecheck

BENCHMARK_MAIN();
