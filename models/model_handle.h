// A type-erased handle to one configured model, for the validators, the CLI and the report.
// The hot loops (benchmarks, renderer) use the concrete model types instead.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "models/half.h"
#include "models/model.h"
#include "models/precision.h"

namespace shadecheck {

enum class Precision { Float, Double, LongDouble };

// Whether a built-in model is also instantiated in binary16 (models/half.h). A model opts in:
// half's largest value is 65504 and its unit roundoff 2⁻¹¹, which only some formulas fit.
enum class HalfInstantiation { Absent, Built };

const char* toString(Precision p);

class ModelHandle {
public:
    // Builds the float, double and long double instantiations of model template M (and the
    // binary16 one where built) from values already validated against M's schema.
    template <template <typename> class M, HalfInstantiation H = HalfInstantiation::Absent>
    static ModelHandle make(const ParameterSet& values);

    const ModelInfo& info() const { return impl_->info; }
    const std::vector<ParameterSpec>& schema() const { return impl_->schema; }
    const ParameterSet& parameters() const { return impl_->values; }

    // The precision the model computes in: what eval, pdf and sample evaluate, and what the
    // validators' tolerances scale with. float64 unless declared or chosen (judgedAt).
    DeclaredPrecision precision() const { return precision_; }

    // The same model evaluated in precision `p`: a built-in model's instantiation of that scalar
    // type; for a plugin, the precision its author computes in (declared, not changed). Throws
    // std::invalid_argument when the model has no such instantiation.
    ModelHandle judgedAt(DeclaredPrecision p) const {
        auto instantiation = impl_->withPrecision(p);
        return ModelHandle(instantiation ? std::move(instantiation) : impl_, p);
    }

    // The instantiation of precision(), in double: what validators measure.
    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const { return impl_->eval(wi, wo); }
    double pdf(const Vec3<double>& wi, const Vec3<double>& wo) const { return impl_->pdf(wi, wo); }
    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u, double uLobe) const {
        return impl_->sample(wo, u, uLobe);
    }

    // The same over spans, in one call: a backend that evaluates in batches (a shader, one
    // dispatch per batch) overrides them; any other evaluates one pair after the other.
    std::vector<Rgb<double>> evalBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const {
        return impl_->evalBatch(pairs);
    }
    std::vector<double> pdfBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const {
        return impl_->pdfBatch(pairs);
    }
    std::vector<std::optional<BrdfSample<double>>> sampleBatch(const Vec3<double>& wo, std::span<const Vec2<double>> u,
                                                              std::span<const double> uLobe) const {
        return impl_->sampleBatch(wo, u, uLobe);
    }

    // Evaluates the instantiation of the given precision. The directions are rounded to that
    // precision first; compare precisions on inputs that are exact in the narrowest one.
    Rgb<long double> evalAt(Precision p, const Vec3<long double>& wi,
                            const Vec3<long double>& wo) const {
        return impl_->evalAt(p, wi, wo);
    }

    // Plugins may not provide every precision.
    bool hasPrecision(Precision p) const { return impl_->hasPrecision(p); }

private:
    struct Interface {
        ModelInfo info;
        std::vector<ParameterSpec> schema;
        ParameterSet values;
        virtual ~Interface() = default;
        // The instantiation that evaluates in that precision; nullptr when the backend computes
        // in whatever its author wrote (a plugin, a table), for which a precision is declared only.
        virtual std::shared_ptr<const Interface> withPrecision(DeclaredPrecision) const { return nullptr; }
        virtual Rgb<double> eval(const Vec3<double>&, const Vec3<double>&) const = 0;
        virtual double pdf(const Vec3<double>&, const Vec3<double>&) const = 0;
        virtual std::optional<BrdfSample<double>> sample(const Vec3<double>&, Vec2<double>, double) const = 0;
        virtual Rgb<long double> evalAt(Precision, const Vec3<long double>&, const Vec3<long double>&) const = 0;
        virtual bool hasPrecision(Precision) const = 0;
        virtual std::vector<Rgb<double>> evalBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const {
            std::vector<Rgb<double>> out;
            out.reserve(pairs.size());
            for (const auto& [wi, wo] : pairs) out.push_back(eval(wi, wo));
            return out;
        }
        virtual std::vector<double> pdfBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const {
            std::vector<double> out;
            out.reserve(pairs.size());
            for (const auto& [wi, wo] : pairs) out.push_back(pdf(wi, wo));
            return out;
        }
        // u and uLobe have one entry per sample.
        virtual std::vector<std::optional<BrdfSample<double>>> sampleBatch(const Vec3<double>& wo,
                                                                          std::span<const Vec2<double>> u,
                                                                          std::span<const double> uLobe) const {
            std::vector<std::optional<BrdfSample<double>>> out;
            out.reserve(u.size());
            for (std::size_t k = 0; k < u.size(); ++k) out.push_back(sample(wo, u[k], uLobe[k]));
            return out;
        }
    };

    template <template <typename> class M, HalfInstantiation H>
    struct Concrete;

public:
    // For handles whose model lives elsewhere (a plugin in a child process).
    using Backend = Interface;
    explicit ModelHandle(std::shared_ptr<const Interface> impl, DeclaredPrecision precision = DeclaredPrecision::Float64)
        : impl_(std::move(impl)), precision_(precision) {}

private:
    std::shared_ptr<const Interface> impl_;
    DeclaredPrecision precision_ = DeclaredPrecision::Float64;
};

// A backend that passes each single call to the handle it wraps, for one that changes only
// some. Its batches go through its own single calls (Interface's defaults), so a change to one
// call reaches its batches too; it has no other precision unless it says how to wrap one.
struct ModelDecorator : ModelHandle::Backend {
    ModelHandle inner;
    explicit ModelDecorator(ModelHandle wrapped) : inner(std::move(wrapped)) {
        info = inner.info();
        schema = inner.schema();
        values = inner.parameters();
    }
    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const override { return inner.eval(wi, wo); }
    double pdf(const Vec3<double>& wi, const Vec3<double>& wo) const override { return inner.pdf(wi, wo); }
    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u, double uLobe) const override {
        return inner.sample(wo, u, uLobe);
    }
    Rgb<long double> evalAt(Precision p, const Vec3<long double>& wi, const Vec3<long double>& wo) const override {
        return inner.evalAt(p, wi, wo);
    }
    bool hasPrecision(Precision p) const override { return inner.hasPrecision(p); }
};

template <template <typename> class M, HalfInstantiation H>
struct ModelHandle::Concrete final : ModelHandle::Interface {
    static_assert(ReflectionModel<M<float>> && ReflectionModel<M<double>> &&
                  ReflectionModel<M<long double>>);
    static constexpr bool kHalfBuilt = H == HalfInstantiation::Built;
    struct NoInstantiation {};

    M<float> single;
    M<double> dbl;
    M<long double> extended;
    [[no_unique_address]] std::conditional_t<kHalfBuilt, M<Half>, NoInstantiation> half;
    DeclaredPrecision precision = DeclaredPrecision::Float64;

    explicit Concrete(const ParameterSet& v)
        : single(M<float>::fromParameters(v)),
          dbl(M<double>::fromParameters(v)),
          extended(M<long double>::fromParameters(v)) {
        if constexpr (kHalfBuilt) half = M<Half>::fromParameters(v);
        info = M<double>::info();
        schema = M<double>::schema();
        values = v;
    }

    std::shared_ptr<const Interface> withPrecision(DeclaredPrecision p) const override {
        if (p == DeclaredPrecision::Float16 && !kHalfBuilt)
            throw std::invalid_argument("model '" + info.name +
                                        "' has no float16 instantiation (float64 and float32 are built)");
        auto copy = std::make_shared<Concrete>(*this);
        copy->precision = p;
        return copy;
    }

    // Calls f(instantiation, scalar tag) for the instantiation of `precision`.
    template <typename F>
    decltype(auto) inPrecision(F&& f) const {
        if constexpr (kHalfBuilt)
            if (precision == DeclaredPrecision::Float16) return f(half, Half{});
        if (precision == DeclaredPrecision::Float32) return f(single, float{});
        return f(dbl, double{});
    }

    // Directions and random numbers are rounded to the model's scalar type first, as a caller in
    // that precision holds them; a random number stays below 1 (1 − 2⁻⁵³ may round to 1).
    template <typename S>
    static S belowOne(double u) {
        using std::min;
        return min(static_cast<S>(u), belowOneOf<S>());
    }
    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        return inPrecision([&]<typename S>(const auto& m, S) {
            return rgbCast<double>(m.eval(vecCast<S>(wi), vecCast<S>(wo)));
        });
    }
    double pdf(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        return inPrecision([&]<typename S>(const auto& m, S) {
            return static_cast<double>(m.pdf(vecCast<S>(wi), vecCast<S>(wo)));
        });
    }
    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u,
                                             double uLobe) const override {
        return inPrecision([&]<typename S>(const auto& m, S) -> std::optional<BrdfSample<double>> {
            const auto s = m.sample(vecCast<S>(wo), Vec2<S>{belowOne<S>(u.x), belowOne<S>(u.y)}, belowOne<S>(uLobe));
            if (!s) return std::nullopt;
            return BrdfSample<double>{vecCast<double>(s->wi), rgbCast<double>(s->f), static_cast<double>(s->pdf),
                                      rgbCast<double>(s->weight), s->lobe};
        });
    }
    Rgb<long double> evalAt(Precision p, const Vec3<long double>& wi,
                            const Vec3<long double>& wo) const override {
        switch (p) {
            case Precision::Float:
                return rgbCast<long double>(single.eval(vecCast<float>(wi), vecCast<float>(wo)));
            case Precision::Double:
                return rgbCast<long double>(dbl.eval(vecCast<double>(wi), vecCast<double>(wo)));
            case Precision::LongDouble:
                break;
        }
        return extended.eval(wi, wo);
    }
    bool hasPrecision(Precision) const override { return true; }
};

template <template <typename> class M, HalfInstantiation H>
ModelHandle ModelHandle::make(const ParameterSet& values) {
    validateParameters(M<double>::schema(), values);
    return ModelHandle(std::make_shared<const Concrete<M, H>>(values));
}

}  // namespace shadecheck
