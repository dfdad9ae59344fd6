// The registry of built-in models: every model with its schema and parameter presets, so
// validators, benchmarks and the CLI can enumerate them by name.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "models/model_handle.h"

namespace shadecheck {

struct ModelEntry {
    ModelInfo info;
    std::vector<ParameterSpec> schema;
    // The model's named presets ("typical" first), then one preset per end of each declared
    // parameter range ("<param>-min", "<param>-max"), others at their defaults.
    std::vector<Preset> presets;
    std::function<ModelHandle(const ParameterSet&)> create;
    // What create's handles compute in: float64 for the built-in models (judgedAt chooses another
    // instantiation), what a plugin declares for its models.
    DeclaredPrecision precision = DeclaredPrecision::Float64;
    // Whether judgedAt(float16) has a binary16 instantiation to evaluate; such models also carry
    // the tag "float16".
    bool float16Built = false;

    const Preset* findPreset(std::string_view name) const;
};

// Every built-in model, in a fixed order.
const std::vector<ModelEntry>& builtinModels();

// nullptr when no built-in model has that name.
const ModelEntry* findModel(std::string_view name);

// Registry entry for model template M: its presets plus generated range-end presets. Its handles
// evaluate the instantiation M<Scalar>, judged at that scalar type's precision: a user's C++
// model that ships in float is registered as makeEntry<MyBrdf, float>() (float32). Built-in
// models with a binary16 instantiation are registered with H = HalfInstantiation::Built.
template <template <typename> class M, typename Scalar = double, HalfInstantiation H = HalfInstantiation::Absent>
ModelEntry makeEntry();

std::vector<Preset> withRangeEndPresets(std::vector<Preset> named,
                                        const std::vector<ParameterSpec>& schema);

template <template <typename> class M, typename Scalar, HalfInstantiation H>
ModelEntry makeEntry() {
    constexpr DeclaredPrecision precision = precisionOf<Scalar>();
    ModelEntry entry;
    entry.info = M<double>::info();
    entry.schema = M<double>::schema();
    entry.presets = withRangeEndPresets(M<double>::presets(), entry.schema);
    entry.precision = precision;
    entry.float16Built = H == HalfInstantiation::Built;
    if (entry.float16Built) entry.info.tags.push_back("float16");
    entry.create = [](const ParameterSet& values) {
        ModelHandle handle = ModelHandle::make<M, H>(values);
        return precision == DeclaredPrecision::Float64 ? handle : handle.judgedAt(precision);
    };
    return entry;
}

}  // namespace shadecheck
