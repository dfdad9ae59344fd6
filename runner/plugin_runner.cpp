#include "runner/plugin_runner.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <nlohmann/json.hpp>

#include "plugin/isolated_process.h"
#include "plugin/plugin_library.h"
#include "report/json_report.h"
#include "runner/crash_result.h"
#include "runner/differential.h"
#include "validators/suite.h"

namespace shadecheck::runner {

std::vector<PluginModel> describePlugin(const PluginRunOptions& o) {
    ChildOutcome out = runIsolated({o.self.string(), "__plugin-worker", "--describe", o.plugin.string()}, o.timeout);
    if (out.kind != ChildOutcome::Kind::Exited || out.exitCode != 0) {
        std::string why = out.kind == ChildOutcome::Kind::Exited ? out.errorTail(5) : out.describe();
        throw PluginError(o.plugin.string() + ": loading the plugin failed: " + why);
    }
    std::vector<PluginModel> models;
    for (const auto& line : out.protocolLines()) {
        auto j = nlohmann::json::parse(line);
        models.push_back({j.at("model").get<std::string>(), j.at("presets").get<std::vector<std::string>>(),
                          j.at("precision").get<std::string>()});
    }
    return models;
}

std::vector<ValidationResult> validatePlugin(const PluginRunOptions& o) {
    std::vector<ValidationResult> results;
    std::vector<std::string> validators;
    for (const auto& v : allValidators())
        if (o.validator.empty() || v.name == o.validator) validators.push_back(v.name);
    for (const auto& declared : describePlugin(o)) {
        if (!o.model.empty() && declared.name != o.model) continue;
        for (const auto& preset : declared.presets) {
            if (!o.preset.empty() && preset != o.preset) continue;
            std::vector<std::string> remaining = validators;
            while (!remaining.empty()) {
                std::string list;
                for (const auto& v : remaining) list += (list.empty() ? "" : ",") + v;
                const std::vector<std::string> argv = {o.self.string(),
                                                       "__plugin-worker",
                                                       o.plugin.string(),
                                                       declared.name,
                                                       preset,
                                                       list,
                                                       toString(o.tier),
                                                       o.seed ? std::to_string(*o.seed) : "derived",
                                                       o.precision ? toString(*o.precision) : "declared"};
                ChildOutcome out = runIsolated(argv, o.timeout);
                std::size_t done = 0;
                for (const auto& line : out.protocolLines()) {
                    if (done == remaining.size()) break;  // one line per validator asked for, no more
                    results.push_back(parseResultJsonLine(line, "plugin worker for " + declared.name + "/" + preset));
                    ++done;
                }
                remaining.erase(remaining.begin(), remaining.begin() + static_cast<std::ptrdiff_t>(done));
                if (remaining.empty()) break;
                // The validator it was running when it died, or when it exited early (a plugin
                // that calls exit(0) ends the child as surely as a crash), fails; the rest run in a
                // new child. A result is never lost because the process ended well. A hang in
                // create() would hang every validator after it the same way: they all fail on this
                // one timeout rather than each wait out its own.
                const bool hungCreating =
                    out.kind == ChildOutcome::Kind::TimedOut && std::string(out.lastCall.function) == "create";
                const std::size_t failed = hungCreating ? remaining.size() : 1;
                for (std::size_t k = 0; k < failed; ++k) {
                    const std::string& validator = remaining[k];
                    const std::string precision = o.precision ? toString(*o.precision) : declared.precision;
                    results.push_back(crashResult(
                        {validator, declared.name, preset, o.tier,
                         reproduceCommand(declared.name, preset, validator,
                                          o.seed.value_or(caseSeed(validator, declared.name, preset)), o.tier,
                                          o.plugin.string(), o.precision ? precision : ""),
                         precision},
                        out));
                }
                remaining.erase(remaining.begin(), remaining.begin() + static_cast<std::ptrdiff_t>(failed));
            }
        }
    }
    return results;
}

// argv: __plugin-worker --describe LIB
//       __plugin-worker LIB MODEL PRESET VALIDATOR[,VALIDATOR...] TIER [SEED]
namespace {

constexpr const char* kPluginMemoryVariable = "SHADECHECK_PLUGIN_MEMORY";

// In the worker, before the plugin is loaded. Not under AddressSanitizer, whose shadow memory
// needs terabytes of address space: sanitizer builds run plugins without the limit.
void limitOwnMemory() {
#if !defined(__SANITIZE_ADDRESS__)
    const char* text = std::getenv(kPluginMemoryVariable);
    if (!text) return;
    const rlim_t bytes = std::strtoull(text, nullptr, 10);
    if (bytes == 0) return;
    const rlimit limit{bytes, bytes};
    ::setrlimit(RLIMIT_AS, &limit);
#endif
}

}  // namespace

void setPluginMemoryLimit(std::uint64_t bytes) { ::setenv(kPluginMemoryVariable, std::to_string(bytes).c_str(), 1); }

int runPluginWorker(int argc, char** argv) {
    limitOwnMemory();
    try {
        if (argc >= 3 && std::string(argv[2]) == "--differential") return runDifferentialWorker(argc, argv);
        if (argc == 4 && std::string(argv[2]) == "--describe") {
            auto library = PluginLibrary::open(argv[3]);
            for (const auto& m : library->models()) {
                nlohmann::json presets = nlohmann::json::array();
                for (const auto& p : m.presets) presets.push_back(p.name);
                writeProtocolLine(
                    nlohmann::json{{"model", m.info.name}, {"presets", presets}, {"precision", toString(m.precision)}}.dump());
            }
            return 0;
        }
        if (argc != 9) {
            std::cerr << "shadecheck __plugin-worker: internal use only\n";
            return 2;
        }
        PluginCallRecord* record = sharedCallRecordFromEnvironment();
        auto library = PluginLibrary::open(argv[2]);
        auto models = library->models(record);
        const ModelEntry* entry = nullptr;
        for (const auto& m : models)
            if (m.info.name == argv[3]) entry = &m;
        if (!entry) throw PluginError(std::string(argv[2]) + ": no model named '" + argv[3] + "'");
        const Preset* preset = entry->findPreset(argv[4]);
        if (!preset) throw PluginError(std::string(argv[2]) + ": model '" + argv[3] + "' has no preset '" + argv[4] + "'");
        Tier tier = Tier::Quick;
        if (!parseTier(argv[6], tier)) throw PluginError(std::string("unknown tier '") + argv[6] + "'");
        ModelHandle handle = entry->create(preset->values);
        const std::string precisionText = argv[8];
        if (precisionText != "declared") {
            const auto precision = parseDeclaredPrecision(precisionText);
            if (!precision) throw PluginError("unknown precision '" + precisionText + "'");
            handle = handle.judgedAt(*precision);
        }
        std::stringstream names(argv[5]);
        for (std::string name; std::getline(names, name, ',');) {
            const ValidatorSpec* spec = findValidator(name);
            if (!spec) throw PluginError("unknown validator '" + name + "'");
            const std::string seedText = argv[7];
            std::uint64_t seed = seedText != "derived" ? std::stoull(seedText) : caseSeed(name, entry->info.name, preset->name);
            ValidationResult r =
                runValidator(*spec, handle, *preset, entry->info.name, tier, seed, preset->name == "typical");
            r.reproduce = reproduceCommand(entry->info.name, preset->name, name, seed, tier, argv[2],
                                           precisionText == "declared" ? "" : precisionText);
            writeProtocolLine(resultToJsonLine(r));
        }
        return 0;
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
}

}  // namespace shadecheck::runner
