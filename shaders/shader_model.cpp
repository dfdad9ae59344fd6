#include "shaders/shader_model.h"

#include <cstring>
#include <mutex>

#include "models/warps.h"
#include "shaders/glsl_program.h"

namespace shadecheck::shaders {
namespace {

// The compiled shader on its device, shared by every handle of the model; one batch at a time.
struct SharedEvaluator {
    BrdfEvaluator evaluator;
    std::mutex mutex;

    SharedEvaluator(const std::vector<std::uint32_t>& spirv, std::uint32_t bytes, const std::string& device)
        : evaluator(spirv, bytes, device) {}
};

// The uniform block's bytes for these parameter values (std140, parameterLayout).
std::vector<std::byte> parameterBytes(const std::vector<ShaderParameter>& parameters, const ParameterSet& values) {
    const ParameterLayout layout = parameterLayout(parameters);
    std::vector<std::byte> bytes(layout.size);
    for (std::size_t k = 0; k < parameters.size(); ++k) {
        const Rgb<double> v = values.color(parameters[k].name);
        std::byte* at = bytes.data() + layout.offsets[k];
        if (parameters[k].kind == ShaderParameterKind::Bool) {
            const std::uint32_t b = v.r != 0.0 ? 1u : 0u;
            std::memcpy(at, &b, sizeof b);
        } else {
            const float channels[3] = {static_cast<float>(v.r), static_cast<float>(v.g), static_cast<float>(v.b)};
            std::memcpy(at, channels, parameters[k].kind == ShaderParameterKind::Color ? 12 : 4);
        }
    }
    return bytes;
}

struct ShaderBackend final : ModelHandle::Backend {
    std::shared_ptr<SharedEvaluator> shared;
    std::vector<std::byte> parameters;

    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        const std::pair<Vec3<double>, Vec3<double>> pair{wi, wo};
        return evalBatch({&pair, 1}).front();
    }
    // One dispatch for the whole batch.
    std::vector<Rgb<double>> evalBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const override {
        std::vector<std::pair<Vec3<float>, Vec3<float>>> inputs;
        inputs.reserve(pairs.size());
        for (const auto& [wi, wo] : pairs) inputs.emplace_back(vecCast<float>(wi), vecCast<float>(wo));
        std::vector<Vec3<float>> results;
        {
            std::lock_guard lock(shared->mutex);
            results = shared->evaluator.evaluate(inputs, parameters);
        }
        std::vector<Rgb<double>> out;
        out.reserve(results.size());
        for (const Vec3<float>& f : results) out.emplace_back(f.x, f.y, f.z);
        return out;
    }
    std::vector<std::optional<BrdfSample<double>>> sampleBatch(const Vec3<double>& wo, std::span<const Vec2<double>> u,
                                                              std::span<const double>) const override {
        std::vector<std::optional<BrdfSample<double>>> out(u.size());
        if (!(wo.z > 0.0)) return out;
        std::vector<std::pair<Vec3<double>, Vec3<double>>> pairs;
        pairs.reserve(u.size());
        for (const Vec2<double>& uk : u) pairs.emplace_back(sampleCosineHemisphere(uk), wo);
        const std::vector<Rgb<double>> f = evalBatch(pairs);
        for (std::size_t k = 0; k < u.size(); ++k)
            out[k] = makeSample(pairs[k].first, f[k], cosineHemispherePdf(pairs[k].first.z), Lobe::Glossy);
        return out;
    }
    double pdf(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        return wo.z > 0.0 ? cosineHemispherePdf(wi.z) : 0.0;
    }
    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u, double uLobe) const override {
        return sampleBatch(wo, {&u, 1}, {&uLobe, 1}).front();
    }
    // The shader computes in float only: no other instantiation to compare.
    Rgb<long double> evalAt(Precision, const Vec3<long double>& wi, const Vec3<long double>& wo) const override {
        return rgbCast<long double>(eval(vecCast<double>(wi), vecCast<double>(wo)));
    }
    bool hasPrecision(Precision p) const override { return p == Precision::Float; }
};

}  // namespace

ModelEntry brdfExplorerModel(const BrdfExplorerFile& file, const Claims& claims, const std::string& device) {
    const std::string name = file.file.stem().string();
    const std::vector<std::uint32_t> spirv = compileComputeShader(brdfComputeShader(file), file.file.string());
    const ParameterLayout layout = parameterLayout(file.parameters);
    auto shared = std::make_shared<SharedEvaluator>(spirv, layout.size, device);

    ModelEntry entry;
    entry.info = {name,
                  "BRDF Explorer file " + file.file.filename().string() + " on " + shared->evaluator.device().name,
                  "",
                  "vec3 BRDF(L, V, N, X, Y) in GLSL",
                  claims,
                  {"shader", "brdf-explorer"}};
    entry.schema = schemaOf(file.parameters);
    entry.precision = DeclaredPrecision::Float32;
    entry.presets = withRangeEndPresets({{"typical", ParameterSet::defaults(entry.schema), false, "the file's defaults"}},
                                        entry.schema);
    entry.create = [shared, parameters = file.parameters, schema = entry.schema, info = entry.info](const ParameterSet& values) {
        validateParameters(schema, values);
        auto backend = std::make_shared<ShaderBackend>();
        backend->info = info;
        backend->schema = schema;
        backend->values = values;
        backend->shared = shared;
        backend->parameters = parameterBytes(parameters, values);
        return ModelHandle(std::shared_ptr<const ModelHandle::Backend>(backend), DeclaredPrecision::Float32);
    };
    return entry;
}

}  // namespace shadecheck::shaders
