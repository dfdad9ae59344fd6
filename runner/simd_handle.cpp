#include "runner/simd_handle.h"

#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include <algorithm>
#include <memory>
#include <optional>

#include "models/batch_eval.h"

namespace shadecheck {
namespace {

template <typename T>
using Aligned = std::vector<T, xsimd::aligned_allocator<T, 64>>;

// Passes every call to the handle it wraps, except its float32 batches of eval.
struct SimdBatches final : ModelDecorator {
    std::shared_ptr<const BatchEvaluator> kernel;

    SimdBatches(ModelHandle wrapped, std::shared_ptr<const BatchEvaluator> batch)
        : ModelDecorator(std::move(wrapped)), kernel(std::move(batch)) {}

    std::shared_ptr<const ModelHandle::Backend> withPrecision(DeclaredPrecision p) const override {
        return std::make_shared<SimdBatches>(inner.judgedAt(p), kernel);
    }

    // The pairs rounded to float, as the scalar instantiation rounds them, in arrays padded to a
    // whole number of lanes (the padding evaluates a valid pair and is dropped).
    std::vector<Rgb<double>> evalBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const override {
        if (inner.precision() != DeclaredPrecision::Float32 || pairs.empty()) return inner.evalBatch(pairs);
        const std::size_t lanes = static_cast<std::size_t>(kernel->lanes());
        const std::size_t padded = (pairs.size() + lanes - 1) / lanes * lanes;
        Aligned<float> in[6], out[3];
        for (auto& a : in) a.assign(padded, 0.0f);
        for (auto& a : out) a.assign(padded, 0.0f);
        for (std::size_t k = 0; k < padded; ++k) {
            const auto& [wi, wo] = pairs[std::min(k, pairs.size() - 1)];
            const double c[6] = {wi.x, wi.y, wi.z, wo.x, wo.y, wo.z};
            for (int j = 0; j < 6; ++j) in[j][k] = static_cast<float>(c[j]);
        }
        kernel->evalRgb({in[0].data(), in[1].data(), in[2].data()}, {in[3].data(), in[4].data(), in[5].data()},
                         {out[0].data(), out[1].data(), out[2].data()}, padded);
        std::vector<Rgb<double>> f(pairs.size());
        for (std::size_t k = 0; k < pairs.size(); ++k) f[k] = {out[0][k], out[1][k], out[2][k]};
        return f;
    }
};

bool hasBatchKernel(const ModelEntry& entry) {
    if (findModel(entry.info.name) != &entry) return false;  // not the built-in entry (a plugin's)
    const std::vector<std::string> names = batchModelNames();
    return std::find(names.begin(), names.end(), entry.info.name) != names.end();
}

}  // namespace

ModelHandle withSimdBatches(const ModelEntry& entry, ModelHandle handle, Isa isa) {
    if (handle.precision() != DeclaredPrecision::Float32 || !hasBatchKernel(entry)) return handle;
    auto kernel = std::make_shared<const BatchEvaluator>(entry.info.name, handle.parameters(), isa);
    const DeclaredPrecision precision = handle.precision();
    return ModelHandle(std::make_shared<SimdBatches>(std::move(handle), std::move(kernel)), precision);
}

}  // namespace shadecheck
