#include "runner/differential.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/command_line.h"
#include "measured/merl_file.h"
#include "plugin/isolated_process.h"
#include "plugin/plugin_library.h"
#include "report/json_report.h"
#include "report/reference_values_file.h"
#include "runner/crash_result.h"
#include "validators/differential.h"
#include "validators/pinned_values.h"
#include "validators/suite.h"

namespace shadecheck::runner {
namespace {

using nlohmann::json;

DifferentialConfig configFor(const DifferentialOptions& o, Tier tier, std::uint64_t seed) {
    DifferentialConfig config;
    config.tier = tier;
    config.seed = seed;
    if (o.tolerance) config.tolerance = *o.tolerance;
    config.comparePdf = config.compareSampling = !o.evalOnly;
    return config;
}

std::string referenceName(const DifferentialOptions& o) {
    if (!o.reference.empty()) return o.reference;
    if (!o.referenceTable.empty()) return o.referenceTable.filename().string();
    return o.referenceValues.filename().string();
}

std::vector<const Preset*> presetsOf(const ModelEntry& model, const std::string& preset, bool onePreset) {
    std::vector<const Preset*> out;
    if (!preset.empty()) {
        const Preset* p = model.findPreset(preset);
        if (!p) {
            std::string known;
            for (const auto& q : model.presets) known += (known.empty() ? "" : ", ") + q.name;
            throw DifferentialInputError("--preset: model '" + model.info.name + "' has no preset '" + preset +
                                         "' (known: " + known + ")");
        }
        out.push_back(p);
    } else if (onePreset) {
        // A table is one material: the candidate's first preset (its typical one) is compared.
        if (!model.presets.empty()) out.push_back(&model.presets.front());
    } else {
        for (const auto& p : model.presets) out.push_back(&p);
    }
    return out;
}

DifferentialReference loadReference(const DifferentialOptions& o) {
    if (!o.reference.empty()) {
        const ModelEntry* model = findModel(o.reference);
        if (!model) {
            std::string known;
            for (const auto& e : builtinModels()) known += (known.empty() ? "" : ", ") + e.info.name;
            throw DifferentialInputError("--reference: no built-in model is named '" + o.reference + "' (known: " +
                                         known + ")");
        }
        return builtinReference(*model);
    }
    std::shared_ptr<const MerlBrdf> table;
    try {
        table = std::make_shared<const MerlBrdf>(readMerlFile(o.referenceTable));
    } catch (const MerlFileError& e) {
        throw DifferentialInputError(std::string("--reference-table: ") + e.what());
    }
    const std::string source = o.referenceTable.stem().string();
    ModelHandle linear = makeMerlModel(table, Interpolation::Multilinear, source, true);
    DifferentialReference reference;
    reference.model.info = linear.info();
    reference.model.create = [linear](const ParameterSet&) { return linear; };
    reference.description = "MERL table " + o.referenceTable.string() + " (multilinear lookup)";
    reference.comparePdf = reference.compareSampling = false;
    const MerlDims dims = table->dims();
    reference.minimumCosine = merlMinimumCosine(dims);
    reference.uncertainty = [linear, dims](const Vec3<double>& wi, const Vec3<double>& wo) {
        return merlLookupSpread(linear, dims, wi, wo);
    };
    return reference;
}

std::string reproduceCommand(const DifferentialOptions& o, const std::string& plugin, const std::string& model,
                             const std::string& preset, std::uint64_t seed, Tier tier) {
    CommandLine command("shadecheck");
    command.arg("validate")
        .optionIfGiven("--plugin", plugin)
        .option("--model", model)
        .optionIfGiven("--preset", preset)
        .optionIfGiven("--reference", o.reference)
        .optionIfGiven("--reference-table", o.referenceTable.string())
        .optionIfGiven("--reference-values", o.referenceValues.string())
        .optionIfGiven("--map", o.map);
    if (o.tolerance) {
        std::ostringstream tolerance;
        tolerance << *o.tolerance;
        command.option("--diff-tolerance", tolerance.str());
    }
    if (o.evalOnly) command.arg("--diff-eval-only");
    return command.option("--validator", "differential")
        .option("--seed", std::to_string(seed))
        .option("--tier", toString(tier))
        .text();
}

ValidationResult compareOne(const ModelEntry& candidate, const DifferentialOptions& o, const std::string& preset,
                            Tier tier, std::optional<std::uint64_t> seed, const std::string& plugin) {
    const std::uint64_t s = seed.value_or(caseSeed("differential", candidate.info.name, referenceName(o)));
    const DifferentialConfig config = configFor(o, tier, s);
    ValidationResult r;
    try {
        if (!o.referenceValues.empty()) {
            std::vector<PinnedValue> values;
            try {
                values = readReferenceValues(o.referenceValues);
            } catch (const ReferenceValuesError& e) {
                throw DifferentialInputError(std::string("--reference-values: ") + e.what());
            }
            r = compareWithPinnedValues(candidate, values, config);
        } else {
            const DifferentialReference reference = loadReference(o);
            const bool table = reference.model.schema.empty() && !o.referenceTable.empty();
            if (table && !o.map.empty())
                throw DifferentialInputError("--map: a table has no parameters to map (--reference-table " +
                                             o.referenceTable.string() + ")");
            r = compareWithReference(candidate, presetsOf(candidate, preset, table), reference,
                                     o.map.empty() ? ParameterMap{} : ParameterMap::parse(o.map), config);
        }
    } catch (const ParameterError& e) {  // a bad map, or a pinned record with bad parameters
        throw DifferentialInputError(e.what());
    }
    r.reproduce = reproduceCommand(o, plugin, candidate.info.name, preset, s, tier);
    return r;
}

// What a worker compares: the options, and the candidate's model, preset, tier and seed.
json requestJson(const DifferentialOptions& o, const std::string& model, const std::string& preset, Tier tier,
                 std::optional<std::uint64_t> seed, bool write) {
    json j = {{"reference", o.reference},
              {"referenceTable", o.referenceTable.string()},
              {"referenceValues", o.referenceValues.string()},
              {"writeReferenceValues", o.writeReferenceValues.string()},
              {"pinCount", o.pinCount},
              {"map", o.map},
              {"evalOnly", o.evalOnly},
              {"model", model},
              {"preset", preset},
              {"tier", toString(tier)},
              {"write", write}};
    if (o.tolerance) j["tolerance"] = *o.tolerance;
    if (seed) j["seed"] = *seed;
    return j;
}

std::vector<std::string> pluginModels(const PluginRunOptions& p) {
    std::vector<std::string> models;
    for (const auto& declared : describePlugin(p))
        if (p.model.empty() || declared.name == p.model) models.push_back(declared.name);
    if (models.empty()) throw DifferentialInputError("--model: the plugin " + p.plugin.string() + " has no model '" + p.model + "'");
    return models;
}

// `candidate`: the plugin's library, or "-" for the shader the request names.
ChildOutcome runWorker(const std::filesystem::path& self, std::chrono::milliseconds timeout, const std::string& candidate,
                       const json& request) {
    ChildOutcome out = runIsolated({self.string(), "__plugin-worker", "--differential", candidate, request.dump()}, timeout);
    if (out.kind == ChildOutcome::Kind::Exited && out.exitCode == 2)
        throw DifferentialInputError(out.errorTail(5));
    return out;
}

ChildOutcome runWorker(const PluginRunOptions& p, const json& request) {
    return runWorker(p.self, p.timeout, p.plugin.string(), request);
}

}  // namespace

void checkDifferentialOptions(const DifferentialOptions& o) {
    int kinds = !o.reference.empty() + !o.referenceTable.empty() + !o.referenceValues.empty();
    if (kinds > 1)
        throw DifferentialInputError("give one of --reference, --reference-table and --reference-values, not " +
                                     std::to_string(kinds));
    if (o.tolerance && !(*o.tolerance > 0.0))
        throw DifferentialInputError("--diff-tolerance: " + std::to_string(*o.tolerance) + " is not a positive number");
    // An unknown reference is bad input before anything runs.
    if (!o.reference.empty()) loadReference(o);
    if (!o.map.empty() && o.reference.empty() && o.referenceTable.empty())
        throw DifferentialInputError("--map needs --reference (the model whose parameters it sets)");
    if (!o.map.empty()) {
        try {
            ParameterMap::parse(o.map);
        } catch (const ParameterMapError& e) {
            throw DifferentialInputError(e.what());
        }
    }
}

std::vector<ValidationResult> runBuiltinDifferential(const DifferentialOptions& options, const std::string& model,
                                                     const std::string& preset, Tier tier,
                                                     std::optional<std::uint64_t> seed) {
    if (model.empty()) throw DifferentialInputError("--reference needs --model (the candidate) or --plugin");
    const ModelEntry* candidate = findModel(model);
    if (!candidate) throw DifferentialInputError("--model: no built-in model is named '" + model + "'");
    return {compareOne(*candidate, options, preset, tier, seed, "")};
}

ValidationResult runShaderDifferential(const DifferentialOptions& options, const ShaderRunOptions& shader,
                                       const std::string& model, const std::string& preset, Tier tier,
                                       std::optional<std::uint64_t> seed, std::chrono::milliseconds timeout,
                                       const std::filesystem::path& self) {
    json request = requestJson(options, model, preset, tier, seed, false);
    request["shader"] = shaderRunOptionsJson(shader);
    const ChildOutcome out = runWorker(self, timeout, "-", request);
    const std::vector<std::string> got = out.protocolLines();
    if (out.kind == ChildOutcome::Kind::Exited && out.exitCode == 0 && got.size() == 1)
        return parseResultJsonLine(got.front(), "shader worker for " + model);
    const std::uint64_t s = seed.value_or(caseSeed("differential", model, referenceName(options)));
    const std::string reproduce = withShaderSource(reproduceCommand(options, "", model, preset, s, tier), shader);
    return crashResult({"differential", model, "sweep", tier, reproduce, "float32", "shader"}, out);
}

void writeShaderReferenceValues(const DifferentialOptions& options, const ShaderRunOptions& shader,
                                const std::string& preset, Tier tier, std::optional<std::uint64_t> seed,
                                std::chrono::milliseconds timeout, const std::filesystem::path& self) {
    json request = requestJson(options, "", preset, tier, seed, true);
    request["shader"] = shaderRunOptionsJson(shader);
    const ChildOutcome out = runWorker(self, timeout, "-", request);
    if (out.kind != ChildOutcome::Kind::Exited || out.exitCode != 0)
        throw std::runtime_error(shader.file().string() + ": writing reference values failed: the shader's process " +
                             static_cast<const ChildExit&>(out).describe() + ": " + out.errorTail(3));
}

std::vector<ValidationResult> runPluginDifferential(const DifferentialOptions& options, const PluginRunOptions& p) {
    std::vector<ValidationResult> results;
    for (const auto& model : pluginModels(p)) {
        ChildOutcome out = runWorker(p, requestJson(options, model, p.preset, p.tier, p.seed, false));
        bool finished = out.kind == ChildOutcome::Kind::Exited && out.exitCode == 0;
        std::vector<std::string> got = out.protocolLines();
        if (finished && !got.empty()) {
            for (const auto& line : got) results.push_back(parseResultJsonLine(line, "plugin worker for " + model));
        } else {
            std::uint64_t s = p.seed.value_or(caseSeed("differential", model, referenceName(options)));
            const std::string reproduce = reproduceCommand(options, p.plugin.string(), model, p.preset, s, p.tier);
            results.push_back(crashResult({"differential", model, "sweep", p.tier, reproduce}, out));
        }
    }
    return results;
}

void writeBuiltinReferenceValues(const DifferentialOptions& options, const std::string& model,
                                 const std::string& preset, Tier tier, std::optional<std::uint64_t> seed) {
    if (model.empty()) throw DifferentialInputError("--write-reference-values needs --model or --plugin");
    const ModelEntry* entry = findModel(model);
    if (!entry) throw DifferentialInputError("--model: no built-in model is named '" + model + "'");
    writeReferenceValues(options.writeReferenceValues,
                         pinValues(*entry, presetsOf(*entry, preset, false), tier,
                                   seed.value_or(caseSeed("differential", model, "pinned-values")), options.pinCount));
}

void writePluginReferenceValues(const DifferentialOptions& options, const PluginRunOptions& p) {
    pluginModels(p);  // the selection names a model of the plugin
    ChildOutcome out = runWorker(p, requestJson(options, p.model, p.preset, p.tier, p.seed, true));
    if (out.kind != ChildOutcome::Kind::Exited || out.exitCode != 0)
        throw PluginError(p.plugin.string() + ": writing reference values failed: the plugin's process " +
                          out.describe());
}

int runDifferentialWorker(int argc, char** argv) {
    if (argc != 5) {
        std::cerr << "shadecheck __plugin-worker --differential: internal use only\n";
        return 3;
    }
    try {
        const json request = json::parse(argv[4]);
        DifferentialOptions o;
        o.reference = request.at("reference").get<std::string>();
        o.referenceTable = request.at("referenceTable").get<std::string>();
        o.referenceValues = request.at("referenceValues").get<std::string>();
        o.writeReferenceValues = request.at("writeReferenceValues").get<std::string>();
        o.pinCount = request.at("pinCount").get<std::size_t>();
        o.map = request.at("map").get<std::string>();
        o.evalOnly = request.at("evalOnly").get<bool>();
        if (request.contains("tolerance")) o.tolerance = request.at("tolerance").get<double>();
        std::optional<std::uint64_t> seed;
        if (request.contains("seed")) seed = request.at("seed").get<std::uint64_t>();
        Tier tier = Tier::Quick;
        parseTier(request.at("tier").get<std::string>(), tier);
        const std::string model = request.at("model").get<std::string>();
        const std::string preset = request.at("preset").get<std::string>();

        // The candidate: the plugin's models, or the shader's one model (loaded here, in the child).
        std::shared_ptr<PluginLibrary> library;
        std::vector<ModelEntry> models;
        std::optional<ShaderRunOptions> shader;
        if (request.contains("shader")) {
            shader = shaderRunOptionsFromJson(request.at("shader"));
            PluginCallRecord* step = sharedCallRecordFromEnvironment();
            recordStep(step, kPipelineStep);
            models.push_back(loadShaderModel(*shader));
            recordStep(step, "differential");
        } else {
            library = PluginLibrary::open(argv[3]);
            models = library->models(sharedCallRecordFromEnvironment());
        }
        const std::string plugin = shader ? std::string() : std::string(argv[3]);
        if (request.at("write").get<bool>()) {
            std::vector<PinnedValue> values;
            for (const auto& m : models) {
                if (!model.empty() && m.info.name != model) continue;
                auto pins = pinValues(m, presetsOf(m, preset, false), tier,
                                      seed.value_or(caseSeed("differential", m.info.name, "pinned-values")), o.pinCount);
                values.insert(values.end(), pins.begin(), pins.end());
            }
            writeReferenceValues(o.writeReferenceValues, values);
            return 0;
        }
        for (const auto& m : models) {
            if (m.info.name != model) continue;
            ValidationResult r = compareOne(m, o, preset, tier, seed, plugin);
            if (shader) {
                r.reproduce = withShaderSource(r.reproduce, *shader);
                r.notes.insert(r.notes.begin(), shaderNote(m));
            }
            writeProtocolLine(resultToJsonLine(r));
        }
        return 0;
    } catch (...) {
        return reportFailure({}, std::cerr);  // the parent prefixes the worker's message
    }
}

}  // namespace shadecheck::runner
