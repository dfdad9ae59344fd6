#include "runner/validate.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "runner/differential.h"
#include "runner/plugin_runner.h"
#include "shaders/shader_file.h"

namespace shadecheck::runner {
namespace {

constexpr std::string_view kCommand = "shadecheck validate";

// The request as checked: every option in range, every output writable, before any work.
struct CheckedRequest {
    Tier tier = Tier::Quick;
    Shard shard;
    PluginRunOptions plugin;  // used when options.plugin is given
    std::filesystem::path self;                    // this executable, run as the plugin or shader worker
    std::chrono::milliseconds childTimeout{120000};  // per plugin or shader child process
    bool differentialOnly = false;
    std::optional<DeclaredPrecision> precision;  // --precision; else float64, or what a plugin declares
};

// Throws bad usage (std::invalid_argument, OutputRefused, DifferentialInputError) naming the
// option and the value.
CheckedRequest checkRequest(const ValidateOptions& options, const std::filesystem::path& self) {
    CheckedRequest request;
    request.tier = tierOption(options.tier);
    request.shard = shardOption(options.shard);
    if (!options.precision.empty()) {
        request.precision = parseDeclaredPrecision(options.precision);
        if (!request.precision)
            throw std::invalid_argument("--precision: '" + options.precision + "' is not float64, float32 or float16");
    }
    std::ostringstream problem;
    // A day bounds the conversion to milliseconds, and one millisecond (the resolution it is kept
    // at) is the least; NaN fails both comparisons.
    constexpr double kMinPluginTimeoutSeconds = 0.001, kMaxPluginTimeoutSeconds = 86400.0;
    if (!(options.pluginTimeoutSeconds >= kMinPluginTimeoutSeconds && options.pluginTimeoutSeconds <= kMaxPluginTimeoutSeconds)) {
        problem << "--plugin-timeout: " << options.pluginTimeoutSeconds << " is not a number of seconds in ["
                << kMinPluginTimeoutSeconds << ", " << kMaxPluginTimeoutSeconds << "]";
        throw std::invalid_argument(problem.str());
    }
    constexpr double kMinPluginMemoryMiB = 64, kMaxPluginMemoryMiB = 1048576;  // 64 MiB to 1 TiB
    if (!(options.pluginMemoryMiB >= kMinPluginMemoryMiB && options.pluginMemoryMiB <= kMaxPluginMemoryMiB)) {
        problem << "--plugin-memory: " << options.pluginMemoryMiB << " is not a number of MiB in [" << kMinPluginMemoryMiB
                << ", " << std::fixed << std::setprecision(0) << kMaxPluginMemoryMiB << "]";
        throw std::invalid_argument(problem.str());
    }
    // The differential check (--reference, --reference-table, --reference-values) adds one
    // result per candidate model; `--validator differential` runs it alone.
    const DifferentialOptions& differential = options.differential;
    request.differentialOnly = options.selection.validator == "differential";
    checkDifferentialOptions(differential);
    if (request.differentialOnly && !differential.comparing())
        throw std::invalid_argument("--validator differential needs --reference, --reference-table or --reference-values");
    std::vector<std::filesystem::path> inputs{options.plugin, differential.referenceTable, differential.referenceValues,
                                              options.shader.brdfExplorer};
    if (!options.shader.plainFile().empty()) {
        inputs.push_back(options.shader.plainFile());
        inputs.push_back(shaders::descriptionPath(options.shader.plainFile()));
    }
    checkOutputs(options.outputs, inputs);
    if (options.shader.given() && !options.plugin.empty())
        throw std::invalid_argument("--brdf-explorer, --glsl or --hlsl, and --plugin: give one candidate at a time");
    if (options.shader.filesGiven() > 1)
        throw std::invalid_argument("--brdf-explorer, --glsl and --hlsl: give one shader at a time");
    if (!options.shader.given() && !options.shader.vulkanDevice.empty())
        throw std::invalid_argument("--vulkan-device: only with --brdf-explorer, --glsl or --hlsl");
    if (options.shader.brdfExplorer.empty() && !options.shader.claims.empty())
        throw std::invalid_argument(
            options.shader.plainFile().empty()
                ? "--claims: only with --brdf-explorer"
                : "--claims: only with --brdf-explorer (a GLSL or HLSL file states its claims in " +
                      shaders::descriptionPath(options.shader.plainFile()).filename().string() + ")");
    parseClaims(options.shader.claims);
    if (!differential.writeReferenceValues.empty()) checkOutputs({.json = differential.writeReferenceValues}, inputs);
    request.self = self;
    request.childTimeout = std::chrono::milliseconds(static_cast<long long>(options.pluginTimeoutSeconds * 1000));
    if (options.plugin.empty()) return request;

    if (request.shard.count > 1)
        throw std::invalid_argument("--shard " + request.shard.text() +
                                    " with --plugin: a plugin's cases are not sharded (each shard would run all of them); "
                                    "run the plugin unsharded");
    if (!options.selection.tag.empty() && !request.differentialOnly)
        throw std::invalid_argument("--tag selects built-in models; a plugin's models carry no tags (use --model)");
    PluginRunOptions& p = request.plugin;
    p.plugin = std::filesystem::absolute(options.plugin);
    p.model = options.selection.model;
    p.preset = options.selection.preset;
    p.validator = options.selection.validator;
    p.tier = request.tier;
    p.seed = options.seed;
    p.timeout = request.childTimeout;
    p.precision = request.precision;
    p.self = self;
    return request;
}

// Only some built-in models are instantiated in binary16 (models/half.h); a selection that
// holds any other is refused rather than judged in part.
void requireFloat16Instantiations(const std::vector<SuiteCase>& cases) {
    std::vector<std::string> lacking;
    for (const SuiteCase& c : cases)
        if (!c.model->float16Built && std::find(lacking.begin(), lacking.end(), c.model->info.name) == lacking.end())
            lacking.push_back(c.model->info.name);
    if (lacking.empty()) return;
    std::string built;
    for (const ModelEntry& m : builtinModels())
        if (m.float16Built) built += (built.empty() ? "" : ", ") + m.info.name;
    constexpr std::size_t kNamesShown = 4;
    std::string names;
    for (std::size_t i = 0; i < lacking.size() && i < kNamesShown; ++i) names += (i == 0 ? "" : ", ") + lacking[i];
    if (lacking.size() > kNamesShown) names += ", ...";
    throw std::invalid_argument("--precision float16: " + std::to_string(lacking.size()) +
                                " selected model(s) have no float16 instantiation (" + names +
                                "); those with one carry the tag float16: " + built);
}

// The property results of the selection: the plugin's cases, or this shard's built-in ones (with
// the enumeration of the whole selection, which a merge of shards must cover).
std::vector<ValidationResult> propertyResults(const ValidateOptions& options, const CheckedRequest& request,
                                              const std::vector<ModelEntry>& shaderModels, Enumeration& enumeration,
                                              std::ostream& progress) {
    if (options.shader.given()) {
        std::string error;
        const auto cases =
            selectCases(shaderModels, "model of " + options.shader.file().filename().string(), options.selection, error);
        if (!cases) throw std::invalid_argument(error);
        enumeration = enumerationOfCases(*cases);
        return runShaderCases(options.shader, shardCases(*cases, request.shard), request.tier, options.seed,
                              request.precision, request.childTimeout, request.self);
    }
    if (!options.plugin.empty()) {
        std::vector<ValidationResult> results = validatePlugin(request.plugin);
        if (results.empty())
            throw std::invalid_argument("the selection names no model, preset or validator of " + request.plugin.plugin.string());
        return results;
    }
    std::string error;
    const auto cases = selectBuiltinCases(options.selection, error);
    if (!cases) throw std::invalid_argument(error);
    if (request.precision == DeclaredPrecision::Float16) requireFloat16Instantiations(*cases);
    enumeration = enumerationOfCases(*cases);
    return runCases(shardCases(*cases, request.shard), request.tier, options.seed, request.precision, progress,
                    progressWanted());
}

std::vector<ValidationResult> differentialResults(const ValidateOptions& options, const CheckedRequest& request,
                                                  const std::vector<ModelEntry>& shaderModels) {
    const Selection& s = options.selection;
    if (options.shader.given()) {
        std::vector<ValidationResult> results;
        for (const ModelEntry& model : shaderModels)
            results.push_back(runShaderDifferential(options.differential, options.shader, model.info.name, s.preset,
                                                    request.tier, options.seed, request.childTimeout, request.self));
        return results;
    }
    return options.plugin.empty() ? runBuiltinDifferential(options.differential, s.model, s.preset, request.tier, options.seed)
                                  : runPluginDifferential(options.differential, request.plugin);
}

void printDetails(const ValidationResult& r, std::ostream& out) {
    for (const auto& note : r.notes) out << "    note: " << note << "\n";
    for (const auto& m : r.measures) out << "    " << m.name << " = " << m.value << "\n";
    for (const auto& run : r.runs) out << "    run seed " << run.seed << ", " << run.samples << " samples: " << run.summary << "\n";
    for (const auto& c : r.curves) {
        out << "    curve " << c.name << " (" << c.xLabel << " -> " << c.yLabel << "):";
        for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) out << " " << c.x[i] << ":" << c.y[i];
        out << "\n";
    }
}

void printResults(const std::vector<ValidationResult>& results, bool verbose, std::ostream& out) {
    for (const auto& r : results) {
        out << summaryLine(r) << "\n    reproduce: " << r.reproduce << "\n";
        if (!r.message.empty() && r.verdict != Verdict::Pass) out << "    " << r.message << "\n";
        if (verbose) printDetails(r, out);
    }
    const VerdictCounts c = countVerdicts(results);
    out << results.size() << " results: " << c.fail << " failed, " << c.error << " errors, " << c.unexpectedPass
        << " unexpected passes\n";
}

}  // namespace

int runValidate(const ValidateOptions& options, const std::filesystem::path& self, std::ostream& out,
                std::ostream& err) {
    CheckedRequest request;
    if (const auto refused = exitCodeIfItThrows(kCommand, err, [&] { request = checkRequest(options, self); }))
        return *refused;
    // The plugin workers inherit the limit through the environment and apply it to themselves.
    setPluginMemoryLimit(static_cast<std::uint64_t>(options.pluginMemoryMiB * 1024.0 * 1024.0));
    const DifferentialOptions& differential = options.differential;
    if (!differential.writeReferenceValues.empty()) {
        const auto failed = exitCodeIfItThrows(kCommand, err, [&] {
            if (options.shader.given())
                writeShaderReferenceValues(differential, options.shader, options.selection.preset, request.tier,
                                           options.seed, request.childTimeout, request.self);
            else if (options.plugin.empty())
                writeBuiltinReferenceValues(differential, options.selection.model, options.selection.preset, request.tier,
                                            options.seed);
            else
                writePluginReferenceValues(differential, request.plugin);
        });
        if (failed) return *failed;
        out << "wrote reference values to " << differential.writeReferenceValues.string() << "\n";
        return 0;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<ValidationResult> results;
    Enumeration enumeration;
    const auto failed = exitCodeIfItThrows(kCommand, err, [&] {
        // A shader is compiled and its device looked up here first: its compile errors are bad
        // input before any case runs, and its cases (each in a child that loads it on the device)
        // are its presets. No pipeline is made here: a driver that crashes making it fails the
        // cases, in their children, and the report is still written.
        std::vector<ModelEntry> shaderModels;
        if (options.shader.given()) shaderModels.push_back(loadShaderModel(options.shader, shaders::ShaderPlacement::InWorkers));
        if (!request.differentialOnly) results = propertyResults(options, request, shaderModels, enumeration, err);
        // The differential results belong to the first shard.
        if (differential.comparing() && request.shard.owns(0)) {
            const std::vector<ValidationResult> more = differentialResults(options, request, shaderModels);
            results.insert(results.end(), more.begin(), more.end());
        }
    });
    if (failed) return *failed;
    printResults(results, options.verbose, out);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto unwritten = exitCodeIfItThrows(kCommand, err, [&] {
        writeOutputs(makeReport(results, request.tier, options.seed.value_or(0), request.shard, wall, enumeration),
                     options.outputs);
    });
    return unwritten.value_or(exitCodeFor(results));
}

}  // namespace shadecheck::runner
