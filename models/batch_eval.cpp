#include "models/batch_eval.h"

#include <stdexcept>

#include "models/batch_kernels.h"
#include "models/batch_models.h"
#include "models/registry.h"

namespace shadecheck {
namespace {

// Only called for an ISA the CPU has: a table's first use runs code built for its ISA.
const batch::KernelTable& tableFor(Isa isa) {
    return withKernelIsa(isa,
                         [](auto kernel) -> const batch::KernelTable& { return batch::kernelTable<kernel.value>(); });
}

void requireCpuSupport(Isa isa) {
    if (!cpuSupports(isa))
        throw IsaError("batch evaluation on " + std::string(isaName(isa)) + ": this CPU (" + cpuModel() + ") lacks it");
}

// The first model M of the list named `name`, made from `values` at scalar type T, as `make`
// turns it into a green-channel function.
template <typename T, typename Make, template <typename> class... M>
auto scalarGreen(std::string_view name, const ParameterSet& values, Make make, batch::ModelList<M...>) {
    const ModelEntry* entry = findModel(name);
    if (!entry) throw std::invalid_argument("batch evaluation: no built-in model '" + std::string(name) + "'");
    entry->create(values);
    decltype(make(Lambert<T>{})) green;
    ((!green && M<double>::info().name == name ? (green = make(M<T>::fromParameters(values)), 0) : 0), ...);
    if (!green) throw std::invalid_argument("batch evaluation: model '" + std::string(name) + "' has no batch kernel");
    return green;
}

}  // namespace

FloatGreen scalarFloatGreen(std::string_view model, const ParameterSet& values) {
    auto make = [](auto m) -> FloatGreen { return [m](const Vec3<float>& wi, const Vec3<float>& wo) { return m.eval(wi, wo).g; }; };
    return scalarGreen<float>(model, values, make, batch::BatchModels{});
}

LongDoubleGreen scalarLongDoubleGreen(std::string_view model, const ParameterSet& values) {
    auto make = [](auto m) -> LongDoubleGreen {
        return [m](const Vec3<long double>& wi, const Vec3<long double>& wo) { return m.eval(wi, wo).g; };
    };
    return scalarGreen<long double>(model, values, make, batch::BatchModels{});
}

namespace {

template <template <typename> class... M>
bool callsLibraryPow(std::string_view name, batch::ModelList<M...>) {
    return ((M<double>::info().name == name && batch::kCallsLibraryPow<M<float>>) || ...);
}

}  // namespace

bool batchCallsLibraryPow(std::string_view model) { return callsLibraryPow(model, batch::BatchModels{}); }

std::vector<std::string> batchModelNames() {
    std::vector<std::string> names;
    for (const batch::Kernel& k : tableFor(Isa::Sse2).kernels) names.push_back(k.model);
    return names;
}

BatchEvaluator::BatchEvaluator(std::string_view model, const ParameterSet& values, Isa isa) {
    requireCpuSupport(isa);
    const ModelEntry* entry = findModel(model);
    if (!entry) throw std::invalid_argument("batch evaluation: no built-in model '" + std::string(model) + "'");
    entry->create(values);  // the registry's parameter checks, in baseline code, before any kernel runs
    const batch::KernelTable& table = tableFor(isa);
    for (const batch::Kernel& k : table.kernels) {
        if (k.model != model) continue;
        model_ = std::shared_ptr<const void>(k.make(values), k.destroy);
        eval_ = k.evalGreen;
        evalRgb_ = k.evalRgb;
        isa_ = table.isa;
        lanes_ = table.lanes;
        arch_ = table.arch;
        return;
    }
    throw std::invalid_argument("batch evaluation: model '" + std::string(model) + "' has no batch kernel");
}

void batchPolynomialPow35(Isa isa, const float* x, const float* n, float* out, std::size_t count) {
    requireCpuSupport(isa);
    tableFor(isa).polynomialPow35(x, n, out, count);
}

}  // namespace shadecheck
