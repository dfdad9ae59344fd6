// The trade axes of a single BRDF evaluation: exact vs Schlick Fresnel, library vs polynomial
// pow, float vs double vs long double, scalar vs SIMD batch. Each variant is one template
// instantiation of the model's one formula, timed in float unless the axis is the precision.
#include <cstdio>

#include "bench/trade.h"
#include "bench/trade_eval.h"
#include "models/batch_eval.h"
#include "models/blinn_phong.h"
#include "models/cook_torrance.h"
#include "models/registry.h"

namespace shadecheck::trade {
namespace {

template <template <typename> class M>
ParameterSet typicalValues() {
    return withRangeEndPresets(M<double>::presets(), M<double>::schema()).front().values;
}

template <template <typename> class M>
ReferenceFunction longDoubleReference(const ParameterSet& values) {
    return [model = M<long double>::fromParameters(values)](const Vec3<long double>& wi, const Vec3<long double>& wo) {
        return model.eval(wi, wo).g;
    };
}

template <template <typename> class M, typename T = float>
TradeVariant scalarVariant(const std::string& name, const EvalBench& bench, const ParameterSet& values) {
    return measureEval<T>(name, bench, scalarKernel(M<T>::fromParameters(values)));
}

constexpr const char* kGridMetric =
    "max relative error (green channel) over every pair of a direction grid reaching theta = 89.99 deg, "
    "inputs exact in float";

TradeAxis fresnelGold(TradeSize size) {
    const ParameterSet conductor = typicalValues<CookTorranceGgxSmithCorrelatedConductor>();
    const ParameterSet schlick = typicalValues<CookTorranceGgxSmithCorrelatedSchlick>();  // f0 = gold's F0
    EvalBench bench(size, longDoubleReference<CookTorranceGgxSmithCorrelatedConductor>(conductor));
    TradeAxis axis{"fresnel-gold", "GGX smith-correlated alpha 0.3, gold: exact conductor Fresnel vs Schlick at gold's F0 (float)",
                   "the exact conductor Fresnel model in long double", kGridMetric, "ns per evaluation", {}};
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedConductor>("exact conductor", bench, conductor));
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedSchlick>("schlick", bench, schlick));
    return axis;
}

TradeAxis fresnelGlass(TradeSize size) {
    const ParameterSet dielectric = typicalValues<CookTorranceGgxSmithCorrelatedDielectric>();
    const double eta = dielectric.scalar("eta");
    const double f0 = dielectricF0(eta);
    ParameterSet schlick = typicalValues<CookTorranceGgxSmithCorrelatedSchlick>();
    schlick.set("f0", Rgb<double>(f0));
    EvalBench bench(size, longDoubleReference<CookTorranceGgxSmithCorrelatedDielectric>(dielectric));
    char description[160];
    std::snprintf(description, sizeof description,
                  "GGX smith-correlated alpha 0.3, glass eta %g: exact dielectric Fresnel vs Schlick at F0 = %.4g (float)", eta, f0);
    TradeAxis axis{"fresnel-glass", description, "the exact dielectric Fresnel model in long double", kGridMetric,
                   "ns per evaluation", {}};
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedDielectric>("exact dielectric", bench, dielectric));
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedSchlick>("schlick", bench, schlick));
    return axis;
}

// Light inside glass (eta = 1/1.5): the exact dielectric Fresnel, Schlick at cosθi (the naive
// form, blind to the critical angle) and Schlick at the transmitted cosine with total internal
// reflection.
TradeAxis fresnelInsideGlass(TradeSize size) {
    constexpr double eta = 1.0 / 1.5;
    const double f0 = dielectricF0(eta);
    ParameterSet dielectric = typicalValues<CookTorranceGgxSmithCorrelatedDielectric>();
    dielectric.set("eta", eta);  // below the model's declared range [1, 4]: the exact form holds there too
    ParameterSet naive = typicalValues<CookTorranceGgxSmithCorrelatedSchlick>();
    naive.set("f0", Rgb<double>(f0));
    ParameterSet transmitted = typicalValues<CookTorranceGgxSmithCorrelatedSchlickDielectric>();
    transmitted.set("eta", eta);
    EvalBench bench(size, longDoubleReference<CookTorranceGgxSmithCorrelatedDielectric>(dielectric));
    TradeAxis axis{"fresnel-inside-glass",
                   "GGX smith-correlated alpha 0.3, light inside glass (eta 1/1.5, critical angle 41.8 deg): exact "
                   "dielectric Fresnel vs Schlick at cos(theta_i) vs Schlick at the transmitted cosine (float)",
                   "the exact dielectric Fresnel model in long double", kGridMetric, "ns per evaluation", {}};
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedDielectric>("exact dielectric", bench, dielectric));
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedSchlick>("schlick at cos theta_i", bench, naive));
    axis.variants.push_back(
        scalarVariant<CookTorranceGgxSmithCorrelatedSchlickDielectric>("schlick at cos theta_t", bench, transmitted));
    return axis;
}

// The Blinn-Phong lobe at ke = 32 normalized by the real-time (ke+8)/(8π) and by the exact
// factor; the reference is the exact one in long double, so the real-time variant's error is
// its overshoot of the albedo at normal incidence.
TradeAxis blinnPhongNormalizationAxis(TradeSize size) {
    const ParameterSet values = typicalValues<BlinnPhongNormalizedExact>();  // ks 0.5, ke 32
    EvalBench bench(size, longDoubleReference<BlinnPhongNormalizedExact>(values));
    TradeAxis axis{"blinn-phong-normalization",
                   "blinn-phong ks 0.5, ke 32: real-time (ke+8)/(8pi) vs exact (ke+2)(ke+4)/(8pi(2^(-ke/2)+ke)) "
                   "normalization (float)",
                   "blinn-phong-normalized-exact in long double", kGridMetric, "ns per evaluation", {}};
    axis.variants.push_back(scalarVariant<BlinnPhongNormalized>("(ke+8)/(8pi)", bench, values));
    axis.variants.push_back(scalarVariant<BlinnPhongNormalizedExact>("exact", bench, values));
    return axis;
}

TradeAxis powAxis(TradeSize size) {
    const ParameterSet values = typicalValues<BlinnPhongNormalized>();  // ks 0.5, ke 32
    EvalBench bench(size, longDoubleReference<BlinnPhongNormalized>(values));
    TradeAxis axis{"pow", "blinn-phong-normalized ks 0.5, ke 32: std::pow vs polynomial log2/exp2 pow of stated degrees (float)",
                   "blinn-phong-normalized with std::pow in long double", kGridMetric, "ns per evaluation", {}};
    axis.variants.push_back(scalarVariant<BlinnPhongNormalized>("std::pow", bench, values));
    axis.variants.push_back(scalarVariant<BlinnPhongNormalizedPolyPow24>("polypow24", bench, values));
    axis.variants.push_back(scalarVariant<BlinnPhongNormalizedPolyPow35>("polypow35", bench, values));
    axis.variants.push_back(scalarVariant<BlinnPhongNormalizedPolyPow47>("polypow47", bench, values));
    return axis;
}

TradeAxis precisionAxis(TradeSize size) {
    const ParameterSet values = typicalValues<CookTorranceGgxSmithCorrelatedConductor>();
    EvalBench bench(size, longDoubleReference<CookTorranceGgxSmithCorrelatedConductor>(values));
    TradeAxis axis{"precision", "GGX smith-correlated alpha 0.3, exact gold conductor Fresnel: float vs double vs long double",
                   "the same model in long double (its own error is 0 by definition)", kGridMetric, "ns per evaluation", {}};
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedConductor, float>("float", bench, values));
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedConductor, double>("double", bench, values));
    axis.variants.push_back(scalarVariant<CookTorranceGgxSmithCorrelatedConductor, long double>("long double", bench, values));
    return axis;
}

EvalKernel<float> batchKernel(const BatchEvaluator& batch) {
    return [batch](const SoaView<float>& in, float* out, std::size_t n) {
        batch.evalGreen({in.wix, in.wiy, in.wiz}, {in.wox, in.woy, in.woz}, out, n);
    };
}

TradeAxis simdAxis(TradeSize size) {
    const ParameterSet values = typicalValues<BlinnPhongNormalized>();
    EvalBench bench(size, longDoubleReference<BlinnPhongNormalized>(values));
    TradeAxis axis{"simd", "blinn-phong-normalized ks 0.5, ke 32: scalar float vs xsimd batches of 4, 8 and 16 floats "
                           "(the kernel ISAs this CPU has), std::pow (xsimd::pow in batches) and polynomial pow",
                   "blinn-phong-normalized with std::pow in long double", kGridMetric, "ns per evaluation", {}};
    axis.variants.push_back(scalarVariant<BlinnPhongNormalized>("scalar, std::pow", bench, values));
    axis.variants.push_back(scalarVariant<BlinnPhongNormalizedPolyPow35>("scalar, polypow35", bench, values));
    const std::pair<std::string, std::string> pows[] = {
        {"xsimd::pow", BlinnPhongNormalized<double>::info().name},
        {"polypow24", BlinnPhongNormalizedPolyPow24<double>::info().name},
        {"polypow35", BlinnPhongNormalizedPolyPow35<double>::info().name},
        {"polypow47", BlinnPhongNormalizedPolyPow47<double>::info().name}};
    for (Isa isa : kKernelIsas) {
        if (!cpuSupports(isa)) continue;
        for (const auto& [pow, model] : pows) {
            const BatchEvaluator batch(model, values, isa);
            const std::string prefix = std::string(isaName(isa)) + " x" + std::to_string(batch.lanes()) + ", ";
            axis.variants.push_back(measureEval<float>(prefix + pow, bench, batchKernel(batch)));
        }
    }
    return axis;
}

}  // namespace

std::vector<TradeAxis> brdfAxes(TradeSize size) {
    return {fresnelGold(size), fresnelGlass(size), fresnelInsideGlass(size), blinnPhongNormalizationAxis(size),
            powAxis(size),     precisionAxis(size), simdAxis(size)};
}

}  // namespace shadecheck::trade
