// The cost of one GGX evaluation four ways, on the same 2^16 direction pairs and parameters
// (GGX with height-correlated Smith and Schlick, alpha = 0.25, f0 = (0.9, 0.6, 0.3)):
//   shader/lavapipe       examples/brdf-explorer/ggx.brdf on Vulkan (one dispatch per batch),
//   plugin/float32        the C plugin ggx_plugin_float32 loaded in this process, one call a pair,
//   builtin/scalar/float  the built-in model's float instantiation, one call a pair,
//   builtin/batch/<isa>   the built-in batch kernel of the ISA in use (green channel, SIMD).
// items_per_second is evaluations per second. And what loading a shader costs, for
// examples/glsl/ggx.glsl:
//   shader/compile/glsl-ggx     glslang from the generated GLSL to SPIR-V,
//   shader/pipeline/glsl-ggx    the Vulkan instance, device and compute pipeline from the SPIR-V,
//   shader/lavapipe/glsl-ggx    its eval, one dispatch per batch, as shader/lavapipe/ggx.
// Speed is measured here, never asserted in a test.
#include <benchmark/benchmark.h>
#include <xsimd/xsimd.hpp>

#include <cstring>
#include <vector>

#include "models/batch_eval.h"
#include "models/registry.h"
#include "models/rng.h"
#include "models/warps.h"
#include "plugin/plugin_library.h"
#include "shaders/glsl_program.h"
#include "shaders/shader_file.h"
#include "shaders/shader_model.h"

namespace shadecheck {
namespace {

constexpr std::size_t kPairs = std::size_t(1) << 16;

std::vector<std::pair<Vec3<float>, Vec3<float>>> benchmarkPairs() {
    std::vector<std::pair<Vec3<float>, Vec3<float>>> pairs;
    for (std::size_t i = 0; i < kPairs; ++i) {
        CounterRng rng(0x5ade, i);
        pairs.emplace_back(vecCast<float>(sampleUniformHemisphere(rng.uniform2<double>())),
                           vecCast<float>(sampleUniformHemisphere(rng.uniform2<double>())));
    }
    return pairs;
}

const std::vector<std::pair<Vec3<float>, Vec3<float>>>& pairs() {
    static const auto p = benchmarkPairs();
    return p;
}

// The pairs as a dispatch's inputs: (wi, 0), (wo, 0).
std::vector<shaders::ShaderItem> shaderInputs() {
    std::vector<shaders::ShaderItem> items;
    for (const auto& [wi, wo] : pairs()) items.push_back({wi.x, wi.y, wi.z, 0.0f, wo.x, wo.y, wo.z, 0.0f});
    return items;
}

void shaderOnLavapipe(benchmark::State& state) {
    const shaders::BrdfExplorerFile file = shaders::readBrdfExplorerFile(SHADECHECK_EXAMPLES_DIR "/ggx.brdf");
    const shaders::ParameterLayout layout = shaders::parameterLayout(file.parameters);
    shaders::BrdfEvaluator evaluator(shaders::compileComputeShader(shaders::computeShader(shaders::programOf(file)), "ggx.brdf"),
                                     layout.size, shaders::kDefaultVulkanDevice);
    // roughness 0.5, f0 (0.9, 0.6, 0.3), fresnel on: the file's defaults, written as the block holds them.
    std::vector<std::byte> parameters(layout.size);
    const float roughness = 0.5f, f0[3] = {0.9f, 0.6f, 0.3f};
    const std::uint32_t fresnel = 1;
    std::memcpy(parameters.data() + layout.offsets[0], &roughness, 4);
    std::memcpy(parameters.data() + layout.offsets[1], f0, 12);
    std::memcpy(parameters.data() + layout.offsets[2], &fresnel, 4);
    const std::vector<shaders::ShaderItem> inputs = shaderInputs();
    for (auto _ : state) benchmark::DoNotOptimize(evaluator.run(shaders::ShaderEntry::Eval, inputs, parameters));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPairs));
    state.SetLabel(evaluator.device().name);
}

const shaders::ShaderFile& glslGgx() {
    static const shaders::ShaderFile file = shaders::readShaderFile(SHADECHECK_GLSL_EXAMPLES_DIR "/ggx.glsl");
    return file;
}

void glslCompile(benchmark::State& state) {
    const std::string source = shaders::computeShader(glslGgx().program);
    for (auto _ : state) benchmark::DoNotOptimize(shaders::compileComputeShader(source, "ggx.glsl"));
}

void glslPipeline(benchmark::State& state) {
    const std::vector<std::uint32_t> spirv = shaders::compileComputeShader(shaders::computeShader(glslGgx().program), "ggx.glsl");
    const std::uint32_t bytes = shaders::parameterLayout(glslGgx().program.parameters).size;
    for (auto _ : state) {
        shaders::BrdfEvaluator evaluator(spirv, bytes, shaders::kDefaultVulkanDevice);
        benchmark::DoNotOptimize(&evaluator);
    }
}

// Through the model handle, as the validators call it (the defaults: roughness 0.5, f0 (0.9, 0.6, 0.3)).
void glslOnLavapipe(benchmark::State& state) {
    const ModelEntry model = shaders::shaderFileModel(glslGgx(), shaders::kDefaultVulkanDevice);
    const ModelHandle handle = model.create(model.findPreset("typical")->values);
    std::vector<std::pair<Vec3<double>, Vec3<double>>> inputs;
    for (const auto& [wi, wo] : pairs()) inputs.emplace_back(vecCast<double>(wi), vecCast<double>(wo));
    for (auto _ : state) benchmark::DoNotOptimize(handle.evalBatch(inputs));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPairs));
}

void pluginFloat32(benchmark::State& state) {
    const auto library = PluginLibrary::open(SHADECHECK_PLUGIN_DIR "/ggx_plugin_float32.so");
    const ModelEntry model = library->models().front();
    const ModelHandle handle = model.create(model.presets.front().values);  // typical: roughness 0.5
    for (auto _ : state)
        for (const auto& [wi, wo] : pairs()) benchmark::DoNotOptimize(handle.eval(vecCast<double>(wi), vecCast<double>(wo)));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPairs));
}

ParameterSet builtinGgx() {
    const ModelEntry* ggx = findModel("cook-torrance-ggx-smith-correlated-schlick");
    ParameterSet values = ParameterSet::defaults(ggx->schema);
    values.set("alpha", 0.25);
    values.set("f0", Rgb<double>(0.9, 0.6, 0.3));
    return values;
}

void builtinScalarFloat(benchmark::State& state) {
    const ModelHandle handle =
        findModel("cook-torrance-ggx-smith-correlated-schlick")->create(builtinGgx()).judgedAt(DeclaredPrecision::Float32);
    for (auto _ : state)
        for (const auto& [wi, wo] : pairs()) benchmark::DoNotOptimize(handle.eval(vecCast<double>(wi), vecCast<double>(wo)));
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPairs));
}

void builtinBatch(benchmark::State& state) {
    const BatchEvaluator batch("cook-torrance-ggx-smith-correlated-schlick", builtinGgx());
    using Aligned = std::vector<float, xsimd::aligned_allocator<float, 64>>;
    Aligned v[7];
    for (auto& a : v) a.resize(kPairs);
    for (std::size_t i = 0; i < kPairs; ++i) {
        const auto& [wi, wo] = pairs()[i];
        v[0][i] = wi.x, v[1][i] = wi.y, v[2][i] = wi.z, v[3][i] = wo.x, v[4][i] = wo.y, v[5][i] = wo.z;
    }
    for (auto _ : state) {
        batch.evalGreen({v[0].data(), v[1].data(), v[2].data()}, {v[3].data(), v[4].data(), v[5].data()}, v[6].data(), kPairs);
        benchmark::DoNotOptimize(v[6].data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kPairs));
    state.SetLabel(std::string(batch.arch()));
}

BENCHMARK(shaderOnLavapipe)->Name("shader/lavapipe/ggx")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(glslOnLavapipe)->Name("shader/lavapipe/glsl-ggx")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(glslCompile)->Name("shader/compile/glsl-ggx")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(glslPipeline)->Name("shader/pipeline/glsl-ggx")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(pluginFloat32)->Name("plugin/float32/ggx")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(builtinScalarFloat)->Name("builtin/scalar/float/ggx")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(builtinBatch)->Name("builtin/batch/ggx")->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace shadecheck

BENCHMARK_MAIN();
