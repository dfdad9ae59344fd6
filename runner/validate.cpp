#include "runner/validate.h"

#include <chrono>
#include <iomanip>
#include <string_view>
#include <optional>
#include <ostream>
#include <vector>

#include "runner/differential.h"
#include "runner/plugin_runner.h"

namespace shadecheck::runner {
namespace {

constexpr std::string_view kCommand = "shadecheck validate";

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

}  // namespace

int runValidate(const ValidateOptions& options, const std::filesystem::path& self, std::ostream& out,
                std::ostream& err) {
    Tier tier = Tier::Quick;
    std::optional<Shard> shard;
    const auto badUsage = exitCodeIfItThrows(kCommand, err, [&] {
        tier = tierOption(options.tier);
        shard = shardOption(options.shard);
    });
    if (badUsage) return *badUsage;
    // A day bounds the conversion to milliseconds, and one millisecond (the resolution it is kept
    // at) is the least; NaN fails both comparisons.
    constexpr double kMinPluginTimeoutSeconds = 0.001, kMaxPluginTimeoutSeconds = 86400.0;
    if (!(options.pluginTimeoutSeconds >= kMinPluginTimeoutSeconds && options.pluginTimeoutSeconds <= kMaxPluginTimeoutSeconds)) {
        err << "shadecheck validate: --plugin-timeout: " << options.pluginTimeoutSeconds << " is not a number of seconds in ["
            << kMinPluginTimeoutSeconds << ", " << kMaxPluginTimeoutSeconds << "]\n";
        return 2;
    }
    constexpr double kMinPluginMemoryMiB = 64, kMaxPluginMemoryMiB = 1048576;  // 64 MiB to 1 TiB
    if (!(options.pluginMemoryMiB >= kMinPluginMemoryMiB && options.pluginMemoryMiB <= kMaxPluginMemoryMiB)) {
        err << "shadecheck validate: --plugin-memory: " << options.pluginMemoryMiB << " is not a number of MiB in ["
            << kMinPluginMemoryMiB << ", " << std::fixed << std::setprecision(0) << kMaxPluginMemoryMiB << "]\n";
        return 2;
    }
    // The plugin workers inherit the limit through the environment and apply it to themselves.
    setPluginMemoryLimit(static_cast<std::uint64_t>(options.pluginMemoryMiB * 1024.0 * 1024.0));
    // The differential check (--reference, --reference-table, --reference-values) adds one
    // result per candidate model; `--validator differential` runs it alone.
    const DifferentialOptions& differential = options.differential;
    const bool differentialOnly = options.selection.validator == "differential";
    if (const auto refused = exitCodeIfItThrows(kCommand, err, [&] { checkDifferentialOptions(differential); })) return *refused;
    if (differentialOnly && !differential.comparing()) {
        err << "shadecheck validate: --validator differential needs --reference, --reference-table or --reference-values\n";
        return 2;
    }
    const std::vector<std::filesystem::path> inputs{options.plugin, differential.referenceTable, differential.referenceValues};
    if (auto refused = refusedOutputs(options.outputs, inputs, err, "shadecheck validate")) return *refused;
    if (!differential.writeReferenceValues.empty()) {
        if (auto refused = refusedOutputs({.json = differential.writeReferenceValues}, inputs, err, "shadecheck validate"))
            return *refused;
    }
    if (!options.plugin.empty() && shard->count > 1) {
        err << "shadecheck validate: --shard " << shard->text() << " with --plugin: a plugin's cases are not sharded "
            << "(each shard would run all of them); run the plugin unsharded\n";
        return 2;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<ValidationResult> results;
    Enumeration enumeration;
    PluginRunOptions p;
    if (!options.plugin.empty()) {
        p.plugin = std::filesystem::absolute(options.plugin);
        p.model = options.selection.model;
        p.preset = options.selection.preset;
        p.validator = options.selection.validator;
        p.tier = tier;
        p.seed = options.seed;
        p.timeout = std::chrono::milliseconds(static_cast<long long>(options.pluginTimeoutSeconds * 1000));
        p.self = self;
    }
    if (!differential.writeReferenceValues.empty()) {
        const auto refused = exitCodeIfItThrows(kCommand, err, [&] {
            if (options.plugin.empty())
                writeBuiltinReferenceValues(differential, options.selection.model, options.selection.preset, tier, options.seed);
            else
                writePluginReferenceValues(differential, p);
        });
        if (refused) return *refused;
        out << "wrote reference values to " << differential.writeReferenceValues.string() << "\n";
        return 0;
    }
    if (!options.plugin.empty() && !differentialOnly) {
        if (!options.selection.tag.empty()) {
            err << "shadecheck validate: --tag selects built-in models; a plugin's models carry no tags (use --model)\n";
            return 2;
        }
        if (const auto refused = exitCodeIfItThrows(kCommand, err, [&] { results = validatePlugin(p); })) return *refused;
        if (results.empty()) {
            err << "shadecheck validate: the selection names no model, preset or validator of " << p.plugin.string() << "\n";
            return 2;
        }
    } else if (options.plugin.empty() && !differentialOnly) {
        std::string error;
        auto cases = selectBuiltinCases(options.selection, error);
        if (!cases) {
            err << "shadecheck validate: " << error << "\n";
            return 2;
        }
        results = runCases(shardCases(*cases, *shard), tier, options.seed, err, progressWanted());
        enumeration = enumerationOfCases(*cases);
    }
    // The differential results belong to the first shard.
    if (differential.comparing() && shard->owns(0)) {
        const auto refused = exitCodeIfItThrows(kCommand, err, [&] {
            std::vector<ValidationResult> more =
                options.plugin.empty()
                    ? runBuiltinDifferential(differential, options.selection.model, options.selection.preset, tier, options.seed)
                    : runPluginDifferential(differential, p);
            results.insert(results.end(), more.begin(), more.end());
        });
        if (refused) return *refused;
    }
    int failed = 0, errors = 0, unexpected = 0;
    for (const auto& r : results) {
        out << summaryLine(r) << "\n    reproduce: " << r.reproduce << "\n";
        if (!r.message.empty() && r.verdict != Verdict::Pass) out << "    " << r.message << "\n";
        if (options.verbose) printDetails(r, out);
        failed += r.verdict == Verdict::Fail;
        errors += r.verdict == Verdict::Error;
        unexpected += r.verdict == Verdict::UnexpectedPass;
    }
    out << results.size() << " results: " << failed << " failed, " << errors << " errors, " << unexpected
        << " unexpected passes\n";
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto unwritten =
        exitCodeIfItThrows(kCommand, err, [&] { writeOutputs(makeReport(results, tier, options.seed.value_or(0), *shard, wall, enumeration), options.outputs); });
    if (unwritten) return *unwritten;
    return exitCodeFor(results);
}

}  // namespace shadecheck::runner
