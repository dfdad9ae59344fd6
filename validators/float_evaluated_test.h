// Test support for the differential check: a candidate that evaluates a model through its float
// instantiation (pdf and sampling stay the double ones), to show float rounding is tolerated.
#pragma once

#include <memory>
#include <optional>

#include "models/registry.h"

namespace shadecheck::test {

struct FloatEvaluated final : ModelHandle::Backend {
    ModelHandle inner;
    explicit FloatEvaluated(ModelHandle model) : inner(std::move(model)) {
        info = inner.info();
        schema = inner.schema();
        values = inner.parameters();
    }
    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        return rgbCast<double>(inner.evalAt(Precision::Float, vecCast<long double>(wi), vecCast<long double>(wo)));
    }
    double pdf(const Vec3<double>& wi, const Vec3<double>& wo) const override { return inner.pdf(wi, wo); }
    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u, double uLobe) const override {
        return inner.sample(wo, u, uLobe);
    }
    Rgb<long double> evalAt(Precision p, const Vec3<long double>& wi, const Vec3<long double>& wo) const override {
        return inner.evalAt(p, wi, wo);
    }
    bool hasPrecision(Precision p) const override { return inner.hasPrecision(p); }
};

inline ModelEntry floatEvaluated(const ModelEntry& entry) {
    ModelEntry out = entry;
    out.create = [create = entry.create](const ParameterSet& values) {
        return ModelHandle(std::make_shared<const FloatEvaluated>(create(values)));
    };
    return out;
}

}  // namespace shadecheck::test
