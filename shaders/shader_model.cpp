#include "shaders/shader_model.h"

#include <cstring>
#include <limits>
#include <mutex>
#include <span>
#include <stdexcept>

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

// The most items one dispatch takes (a device may launch no more than 65535 work groups).
constexpr std::size_t kMaxDispatch = std::size_t(1) << 20;

ShaderItem item(const Vec3<double>& a, const Vec3<double>& b) {
    return {static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z), 0.0f,
            static_cast<float>(b.x), static_cast<float>(b.y), static_cast<float>(b.z), 0.0f};
}

struct ShaderBackend final : ModelHandle::Backend {
    std::shared_ptr<SharedEvaluator> shared;
    std::vector<std::byte> parameters;
    ShaderSampler sampler = ShaderSampler::None;

    std::vector<ShaderItem> run(ShaderEntry entry, const std::vector<ShaderItem>& inputs) const {
        std::vector<ShaderItem> out;
        out.reserve(inputs.size());
        std::lock_guard lock(shared->mutex);
        for (std::size_t begin = 0; begin < inputs.size(); begin += kMaxDispatch) {
            const auto part = std::span(inputs).subspan(begin, std::min(kMaxDispatch, inputs.size() - begin));
            const std::vector<ShaderItem> results = shared->evaluator.run(entry, part, parameters);
            out.insert(out.end(), results.begin(), results.end());
        }
        return out;
    }
    std::vector<ShaderItem> runOnPairs(ShaderEntry entry,
                                       std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const {
        std::vector<ShaderItem> inputs;
        inputs.reserve(pairs.size());
        for (const auto& [wi, wo] : pairs) inputs.push_back(item(wi, wo));
        return run(entry, inputs);
    }

    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        const std::pair<Vec3<double>, Vec3<double>> pair{wi, wo};
        return evalBatch({&pair, 1}).front();
    }
    std::vector<Rgb<double>> evalBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const override {
        std::vector<Rgb<double>> out;
        out.reserve(pairs.size());
        for (const ShaderItem& r : runOnPairs(ShaderEntry::Eval, pairs)) out.emplace_back(r[0], r[1], r[2]);
        return out;
    }
    double pdf(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        const std::pair<Vec3<double>, Vec3<double>> pair{wi, wo};
        return pdfBatch({&pair, 1}).front();
    }
    std::vector<double> pdfBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const override {
        std::vector<double> out;
        out.reserve(pairs.size());
        if (sampler == ShaderSampler::None) {
            for (const auto& [wi, wo] : pairs) out.push_back(wo.z > 0.0 ? cosineHemispherePdf(wi.z) : 0.0);
            return out;
        }
        if (sampler == ShaderSampler::SamplesOnly) {  // SamplerDensity::AtSamplesOnly
            out.assign(pairs.size(), std::numeric_limits<double>::quiet_NaN());
            return out;
        }
        for (const ShaderItem& r : runOnPairs(ShaderEntry::Pdf, pairs)) out.push_back(r[0]);
        return out;
    }
    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u, double uLobe) const override {
        return sampleBatch(wo, {&u, 1}, {&uLobe, 1}).front();
    }
    std::vector<std::optional<BrdfSample<double>>> sampleBatch(const Vec3<double>& wo, std::span<const Vec2<double>> u,
                                                              std::span<const double>) const override {
        std::vector<std::optional<BrdfSample<double>>> out(u.size());
        if (!(wo.z > 0.0)) return out;
        if (sampler == ShaderSampler::None) {
            std::vector<std::pair<Vec3<double>, Vec3<double>>> pairs;
            pairs.reserve(u.size());
            for (const Vec2<double>& uk : u) pairs.emplace_back(sampleCosineHemisphere(uk), wo);
            const std::vector<Rgb<double>> f = evalBatch(pairs);
            for (std::size_t k = 0; k < u.size(); ++k)
                out[k] = makeSample(pairs[k].first, f[k], cosineHemispherePdf(pairs[k].first.z), Lobe::Glossy);
            return out;
        }
        std::vector<ShaderItem> inputs;
        inputs.reserve(u.size());
        for (const Vec2<double>& uk : u) inputs.push_back(item({uk.x, uk.y, 0.0}, wo));
        const std::vector<ShaderItem> drawn = run(ShaderEntry::Sample, inputs);
        for (std::size_t k = 0; k < u.size(); ++k) {
            const ShaderItem& r = drawn[k];
            if (r[3] != 1.0f) continue;
            out[k] = makeSample(Vec3<double>(r[0], r[1], r[2]), Rgb<double>(r[4], r[5], r[6]), double(r[7]), Lobe::Glossy);
        }
        return out;
    }
    // The shader computes in float only: no other instantiation to compare.
    Rgb<long double> evalAt(Precision, const Vec3<long double>& wi, const Vec3<long double>& wo) const override {
        return rgbCast<long double>(eval(vecCast<double>(wi), vecCast<double>(wo)));
    }
    bool hasPrecision(Precision p) const override { return p == Precision::Float; }
};

}  // namespace

ModelEntry shaderModel(const ShaderProgram& program, ModelInfo info, std::vector<Preset> presets,
                       const std::string& deviceName, ShaderPlacement placement) {
    const std::vector<std::uint32_t> spirv = compileProgram(program);
    std::shared_ptr<SharedEvaluator> shared;
    if (placement == ShaderPlacement::InProcess)
        shared = std::make_shared<SharedEvaluator>(spirv, parameterLayout(program.parameters).size, deviceName);
    // The report names the device and its driver ("on llvmpipe (LLVM 15.0.6, 256 bits), driver
    // llvmpipe Mesa 22.3.6 (LLVM 15.0.6)"): a finding may hold on one driver only.
    const VulkanDeviceInfo device = shared ? shared->evaluator.device() : findVulkanDevice(deviceName);
    info.summary += " on " + device.name;
    if (!device.driver.empty()) info.summary += ", driver " + device.driver;
    if (!device.driverInfo.empty()) info.summary += " " + device.driverInfo;

    ModelEntry entry;
    entry.info = std::move(info);
    if (program.sampler == ShaderSampler::SamplesOnly) entry.info.samplerDensity = SamplerDensity::AtSamplesOnly;
    entry.schema = schemaOf(program.parameters);
    entry.precision = DeclaredPrecision::Float32;
    if (presets.empty()) presets.push_back({"typical", ParameterSet::defaults(entry.schema), false, "the file's defaults"});
    entry.presets = withRangeEndPresets(std::move(presets), entry.schema);
    if (!shared) {
        entry.create = [name = entry.info.name](const ParameterSet&) -> ModelHandle {
            throw std::logic_error("shader model '" + name + "' was loaded to run in worker processes only");
        };
        return entry;
    }
    entry.create = [shared, parameters = program.parameters, sampler = program.sampler, schema = entry.schema,
                    info = entry.info](const ParameterSet& values) {
        validateParameters(schema, values);
        auto backend = std::make_shared<ShaderBackend>();
        backend->info = info;
        backend->schema = schema;
        backend->values = values;
        backend->shared = shared;
        backend->parameters = parameterBytes(parameters, values);
        backend->sampler = sampler;
        return ModelHandle(std::shared_ptr<const ModelHandle::Backend>(backend), DeclaredPrecision::Float32);
    };
    return entry;
}

ModelEntry brdfExplorerModel(const BrdfExplorerFile& file, const Claims& claims, const std::string& device,
                             ShaderPlacement placement) {
    ModelInfo info{file.file.stem().string(),
                   "BRDF Explorer file " + file.file.filename().string(),
                   "",
                   file.sampler ? "vec3 BRDF(L, V, N, X, Y) in GLSL, sampled by its isFunc sampleBRDF"
                                : "vec3 BRDF(L, V, N, X, Y) in GLSL",
                   claims,
                   {"shader", "brdf-explorer"}};
    return shaderModel(programOf(file), std::move(info), {}, device, placement);
}

ModelEntry shaderFileModel(const ShaderFile& file, const std::string& device, ShaderPlacement placement) {
    const bool hlsl = file.program.language == ShaderLanguage::Hlsl;
    ModelInfo info{file.name,
                   file.summary.empty() ? (hlsl ? "HLSL file " : "GLSL file ") + file.program.file.filename().string()
                                        : file.summary,
                   file.citation,
                   std::string(file.program.sampler == ShaderSampler::PdfAndSample ? "eval(wi, wo), pdf(wi, wo), sampleBrdf(u, wo)" : "eval(wi, wo)") +
                       (hlsl ? " in HLSL" : " in GLSL"),
                   file.claims,
                   {"shader", hlsl ? "hlsl" : "glsl"}};
    return shaderModel(file.program, std::move(info), file.presets, device, placement);
}

}  // namespace shadecheck::shaders
