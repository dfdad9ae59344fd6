// Test support for the differential check: a candidate that evaluates a model through its float
// instantiation (pdf and sampling stay the double ones), to show float rounding is tolerated.
#pragma once

#include <memory>
#include <optional>

#include "models/registry.h"

namespace shadecheck::test {

struct FloatEvaluated final : ModelDecorator {
    using ModelDecorator::ModelDecorator;
    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        return rgbCast<double>(inner.evalAt(Precision::Float, vecCast<long double>(wi), vecCast<long double>(wo)));
    }
};

inline ModelEntry floatEvaluated(const ModelEntry& entry) {
    ModelEntry out = entry;
    out.create = [create = entry.create](const ParameterSet& values) {
        return ModelHandle(std::make_shared<const FloatEvaluated>(create(values)));
    };
    return out;
}

}  // namespace shadecheck::test
