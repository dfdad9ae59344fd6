#include "plugin/plugin_library.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <set>
#include <span>
#include <string>

#include "io/printable_text.h"
#include "models/warps.h"
#include "shadecheck/plugin.h"

namespace shadecheck {
namespace {

std::string text(const char* s) { return s ? std::string(s) : std::string(); }

Vec3<double> toVec(sc_vec3 v) { return {v.x, v.y, v.z}; }
sc_vec3 toSc(const Vec3<double>& v) { return {v.x, v.y, v.z}; }

void recordCall(PluginCallRecord* record, const char* function, std::initializer_list<double> args) {
    if (!record) return;
    std::strncpy(record->function, function, sizeof record->function - 1);
    record->function[sizeof record->function - 1] = '\0';
    std::size_t i = 0;
    for (double a : args) record->arguments[i++] = a;
    for (; i < std::size(record->arguments); ++i) record->arguments[i] = 0.0;
    ++record->calls;
}

// A configured plugin model: each call goes into the plugin, its inputs recorded first so the
// parent can name the last input after a crash.
struct PluginBackend final : ModelHandle::Backend {
    std::shared_ptr<const PluginLibrary> library;
    const sc_model* model = nullptr;
    void* instance = nullptr;
    PluginCallRecord* record = nullptr;

    ~PluginBackend() override {
        if (model->destroy) model->destroy(instance);
    }

    Rgb<double> eval(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        recordCall(record, "eval", {wi.x, wi.y, wi.z, wo.x, wo.y, wo.z});
        sc_rgb f = model->eval(instance, toSc(wi), toSc(wo));
        return {f.r, f.g, f.b};
    }

    double pdf(const Vec3<double>& wi, const Vec3<double>& wo) const override {
        if (!model->pdf) return wo.z > 0.0 ? cosineHemispherePdf(wi.z) : 0.0;
        recordCall(record, "pdf", {wi.x, wi.y, wi.z, wo.x, wo.y, wo.z});
        return model->pdf(instance, toSc(wi), toSc(wo));
    }

    std::optional<BrdfSample<double>> sample(const Vec3<double>& wo, Vec2<double> u, double uLobe) const override {
        if (!model->sample) {
            // Without the plugin's own sampler: cosine-weighted hemisphere, with the plugin's f.
            if (!(wo.z > 0.0)) return std::nullopt;
            Vec3<double> wi = sampleCosineHemisphere(u);
            return makeSample(wi, eval(wi, wo), cosineHemispherePdf(wi.z), Lobe::Glossy);
        }
        recordCall(record, "sample", {wo.x, wo.y, wo.z, u.x, u.y, uLobe});
        sc_sample s{};
        if (!model->sample(instance, toSc(wo), u.x, u.y, uLobe, &s)) return std::nullopt;
        return BrdfSample<double>{toVec(s.wi), {s.f.r, s.f.g, s.f.b}, s.pdf, {s.weight.r, s.weight.g, s.weight.b},
                                  s.is_delta ? Lobe::Delta : Lobe::Glossy};
    }

    // With the plugin's batch entry points, one call per batch (at most kMaxBatch pairs), the
    // batch's first pair recorded; without them, one call a pair.
    static constexpr std::size_t kMaxBatch = std::size_t(1) << 20;

    template <typename Out, typename Batch>
    void callBatches(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs, const char* name, Batch batch,
                     std::vector<Out>& out) const {
        out.resize(pairs.size());
        std::vector<sc_vec3> wi, wo;
        for (std::size_t begin = 0; begin < pairs.size(); begin += kMaxBatch) {
            const std::size_t count = std::min(kMaxBatch, pairs.size() - begin);
            wi.resize(count);
            wo.resize(count);
            for (std::size_t k = 0; k < count; ++k) {
                wi[k] = toSc(pairs[begin + k].first);
                wo[k] = toSc(pairs[begin + k].second);
            }
            recordCall(record, name,
                       {static_cast<double>(count), wi[0].x, wi[0].y, wi[0].z, wo[0].x, wo[0].y, wo[0].z});
            batch(instance, static_cast<int>(count), wi.data(), wo.data(), out.data() + begin);
        }
    }
    std::vector<Rgb<double>> evalBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const override {
        if (!model->eval_batch) return ModelHandle::Backend::evalBatch(pairs);
        std::vector<sc_rgb> colors;
        callBatches(pairs, "eval_batch", model->eval_batch, colors);
        std::vector<Rgb<double>> out;
        out.reserve(colors.size());
        for (const sc_rgb& f : colors) out.emplace_back(f.r, f.g, f.b);
        return out;
    }
    std::vector<double> pdfBatch(std::span<const std::pair<Vec3<double>, Vec3<double>>> pairs) const override {
        if (!model->pdf_batch || !model->pdf) return ModelHandle::Backend::pdfBatch(pairs);
        std::vector<double> out;
        callBatches(pairs, "pdf_batch", model->pdf_batch, out);
        return out;
    }

    // A plugin evaluates in double only: there is no float or long double instantiation to
    // compare, so the stability validator reports finiteness alone.
    Rgb<long double> evalAt(Precision, const Vec3<long double>& wi, const Vec3<long double>& wo) const override {
        return rgbCast<long double>(eval(vecCast<double>(wi), vecCast<double>(wo)));
    }
    bool hasPrecision(Precision p) const override { return p == Precision::Double; }
};

std::vector<ParameterSpec> schemaOf(const sc_model& m) {
    std::vector<ParameterSpec> schema;
    for (int i = 0; i < m.parameter_count; ++i) {
        const sc_parameter& p = m.parameters[i];
        schema.push_back({text(p.name), p.is_color ? ParameterKind::Color : ParameterKind::Scalar, p.min, p.max,
                          p.is_color ? Rgb<double>(p.default_value[0], p.default_value[1], p.default_value[2])
                                     : Rgb<double>(p.default_value[0]),
                          text(p.description)});
    }
    return schema;
}

// Flattens values in schema order: one slot per scalar, three per colour.
std::vector<double> flatten(const std::vector<ParameterSpec>& schema, const ParameterSet& values) {
    std::vector<double> flat;
    for (const auto& spec : schema) {
        Rgb<double> v = values.color(spec.name);
        flat.push_back(v.r);
        if (spec.kind == ParameterKind::Color) {
            flat.push_back(v.g);
            flat.push_back(v.b);
        }
    }
    return flat;
}

ParameterSet unflatten(const std::vector<ParameterSpec>& schema, const double* flat) {
    ParameterSet values = ParameterSet::defaults(schema);
    std::size_t i = 0;
    for (const auto& spec : schema) {
        if (spec.kind == ParameterKind::Color) {
            values.set(spec.name, Rgb<double>(flat[i], flat[i + 1], flat[i + 2]));
            i += 3;
        } else {
            values.set(spec.name, flat[i++]);
        }
    }
    return values;
}

// A name goes into report lines, file names and reproduce commands (io/printable_text.h).
void checkName(const std::string& where, const char* field, const char* name) {
    if (const auto at = firstControlCharacter(name))
        throw PluginError(where + ": field '" + field + "' holds the control character " + at->describe() +
                          " at byte " + std::to_string(at->offset) + "; names are printable text");
}

// Model `index` of the library's array, as a version-3 description. An older library lays its
// models out without the fields its version lacks: version 1 ends before `precision` (float64),
// version 2 before `eval_batch` (no batch entry points). Each is read with its own stride.
sc_model modelDescription(const sc_plugin& plugin, int index) {
    constexpr std::size_t kVersion1Size = offsetof(sc_model, precision);
    constexpr std::size_t kVersion2Size = offsetof(sc_model, eval_batch);
    static_assert(kVersion1Size % alignof(sc_model) == 0, "version 1's sc_model ended where `precision` begins");
    static_assert(kVersion2Size % alignof(sc_model) == 0, "version 2's sc_model ended where `eval_batch` begins");
    if (plugin.abi_version == SHADECHECK_PLUGIN_ABI_VERSION) return plugin.models[index];
    const std::size_t size = plugin.abi_version == 1 ? kVersion1Size : kVersion2Size;
    sc_model m{};
    std::memcpy(&m, reinterpret_cast<const char*>(plugin.models) + static_cast<std::size_t>(index) * size, size);
    if (plugin.abi_version == 1) m.precision = SC_PRECISION_FLOAT64;
    return m;
}

DeclaredPrecision declaredPrecision(const sc_model& m) {
    switch (m.precision) {
        case SC_PRECISION_FLOAT32: return DeclaredPrecision::Float32;
        case SC_PRECISION_FLOAT16: return DeclaredPrecision::Float16;
        default: break;
    }
    return DeclaredPrecision::Float64;
}

void checkDescription(const std::filesystem::path& path, int index, const sc_model& m) {
    std::string where = path.string() + ": model " + std::to_string(index);
    if (!m.name || !*m.name) throw PluginError(where + ": field 'name' is empty");
    checkName(where, "name", m.name);
    where += " ('" + std::string(m.name) + "')";
    if (!m.eval) throw PluginError(where + ": field 'eval' is NULL (eval is required)");
    if (!m.create) throw PluginError(where + ": field 'create' is NULL");
    if (m.precision != SC_PRECISION_FLOAT64 && m.precision != SC_PRECISION_FLOAT32 && m.precision != SC_PRECISION_FLOAT16)
        throw PluginError(where + ": field 'precision' = " + std::to_string(m.precision) +
                          " is not SC_PRECISION_FLOAT64 (0), SC_PRECISION_FLOAT32 (1) or SC_PRECISION_FLOAT16 (2)");
    if (m.parameter_count < 0 || m.parameter_count > 64 || (m.parameter_count > 0 && !m.parameters))
        throw PluginError(where + ": field 'parameter_count' = " + std::to_string(m.parameter_count) +
                          " does not match its 'parameters' (0 to 64 declared parameters)");
    if (m.preset_count < 0 || m.preset_count > 256 || (m.preset_count > 0 && !m.presets))
        throw PluginError(where + ": field 'preset_count' = " + std::to_string(m.preset_count) + " is invalid");
    for (int i = 0; i < m.parameter_count; ++i) {
        const sc_parameter& p = m.parameters[i];
        if (!p.name || !*p.name) throw PluginError(where + ": parameter " + std::to_string(i) + " has no name");
        checkName(where + ": parameter " + std::to_string(i), "name", p.name);
        if (!(p.min <= p.max) || !std::isfinite(p.min) || !std::isfinite(p.max))
            throw PluginError(where + ": parameter '" + std::string(p.name) + "' has an invalid range [" +
                              std::to_string(p.min) + ", " + std::to_string(p.max) + "]");
    }
    std::set<std::string> presetNames, parameterNames;
    for (int i = 0; i < m.preset_count; ++i) {
        if (!m.presets[i].name || !m.presets[i].values)
            throw PluginError(where + ": preset " + std::to_string(i) + " has no name or no values");
        checkName(where + ": preset " + std::to_string(i), "name", m.presets[i].name);
        if (!presetNames.insert(m.presets[i].name).second)
            throw PluginError(where + ": preset " + std::to_string(i) + ": field 'name' = '" + m.presets[i].name +
                              "' is the name of an earlier preset; names must be unique");
    }
    for (int i = 0; i < m.parameter_count; ++i)
        if (!parameterNames.insert(m.parameters[i].name).second)
            throw PluginError(where + ": parameter " + std::to_string(i) + ": field 'name' = '" + m.parameters[i].name +
                              "' is the name of an earlier parameter; names must be unique");
}

}  // namespace

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::filesystem::path& path) {
    if (!std::filesystem::exists(path)) throw PluginError(path.string() + ": no such plugin library");
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw PluginError(path.string() + ": cannot load: " + text(::dlerror()));
    auto entry = reinterpret_cast<const sc_plugin* (*)()>(::dlsym(handle, "shadecheck_plugin"));
    if (!entry) {
        ::dlclose(handle);
        throw PluginError(path.string() + ": missing symbol 'shadecheck_plugin' (see shadecheck/plugin.h)");
    }
    const sc_plugin* plugin = entry();
    if (!plugin) {
        ::dlclose(handle);
        throw PluginError(path.string() + ": shadecheck_plugin() returned NULL");
    }
    const int version = plugin->abi_version;
    if (version < 1 || version > SHADECHECK_PLUGIN_ABI_VERSION) {
        ::dlclose(handle);
        throw PluginError(path.string() + ": plugin ABI version " + std::to_string(version) +
                          ", but this shadecheck supports versions 1 to " + std::to_string(SHADECHECK_PLUGIN_ABI_VERSION));
    }
    // Read before any dlclose: the description lives in the library's memory.
    const int modelCount = plugin->model_count;
    if (modelCount <= 0 || modelCount > 1024 || !plugin->models) {
        ::dlclose(handle);
        throw PluginError(path.string() + ": field 'model_count' = " + std::to_string(modelCount) +
                          (modelCount > 0 && modelCount <= 1024 ? " with 'models' NULL" : "") +
                          " (a plugin declares 1 to 1024 models)");
    }
    std::vector<sc_model> models;
    try {
        std::set<std::string> names;
        for (int i = 0; i < modelCount; ++i) {
            models.push_back(modelDescription(*plugin, i));
            checkDescription(path, i, models.back());
            // Two models of one name: only one could be selected and judged, the other never.
            if (!names.insert(models.back().name).second)
                throw PluginError(path.string() + ": model " + std::to_string(i) + ": field 'name' = '" +
                                  models.back().name + "' is the name of an earlier model; names must be unique");
        }
    } catch (...) {
        ::dlclose(handle);
        throw;
    }
    return std::shared_ptr<PluginLibrary>(new PluginLibrary(path, handle, std::move(models)));
}

PluginLibrary::PluginLibrary(std::filesystem::path path, void* handle, std::vector<sc_model> models)
    : path_(std::move(path)), handle_(handle), models_(std::move(models)) {}

PluginLibrary::~PluginLibrary() { ::dlclose(handle_); }

std::vector<ModelEntry> PluginLibrary::models(PluginCallRecord* record) const {
    std::vector<ModelEntry> entries;
    for (const sc_model& description : models_) {
        const sc_model* m = &description;
        ModelEntry entry;
        entry.info = {text(m->name),
                      text(m->summary),
                      text(m->citation),
                      text(m->formula),
                      {.reciprocal = m->claims.reciprocal != 0,
                       .energyConserving = m->claims.energy_conserving != 0,
                       .isotropic = m->claims.isotropic != 0,
                       .hasDeltaLobe = m->claims.has_delta_lobe != 0},
                      {"plugin"}};
        entry.schema = schemaOf(*m);
        entry.precision = declaredPrecision(*m);
        std::vector<Preset> named;
        for (int k = 0; k < m->preset_count; ++k)
            named.push_back({text(m->presets[k].name), unflatten(entry.schema, m->presets[k].values),
                             m->presets[k].lossless != 0, ""});
        if (named.empty()) named.push_back({"typical", ParameterSet::defaults(entry.schema), false, "the defaults"});
        entry.presets = withRangeEndPresets(std::move(named), entry.schema);
        auto library = shared_from_this();
        std::vector<ParameterSpec> schema = entry.schema;
        ModelInfo info = entry.info;
        entry.create = [library, m, record, schema, info](const ParameterSet& values) {
            validateParameters(schema, values);
            auto backend = std::make_shared<PluginBackend>();
            backend->info = info;
            backend->schema = schema;
            backend->values = values;
            backend->library = library;
            backend->model = m;
            backend->record = record;
            std::vector<double> flat = flatten(schema, values);
            recordCall(record, "create", {});
            backend->instance = m->create(flat.data());
            return ModelHandle(std::shared_ptr<const ModelHandle::Backend>(backend), declaredPrecision(*m));
        };
        entries.push_back(std::move(entry));
    }
    return entries;
}

}  // namespace shadecheck
