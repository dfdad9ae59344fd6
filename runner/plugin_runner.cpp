#include "runner/plugin_runner.h"

#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <nlohmann/json.hpp>

#include "plugin/isolated_process.h"
#include "plugin/plugin_library.h"
#include "runner/crash_result.h"
#include "runner/differential.h"
#include "runner/isolated_validators.h"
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
            auto argv = [&](const std::string& list) {
                return std::vector<std::string>{o.self.string(),
                                                "__plugin-worker",
                                                o.plugin.string(),
                                                declared.name,
                                                preset,
                                                list,
                                                toString(o.tier),
                                                o.seed ? std::to_string(*o.seed) : "derived",
                                                o.precision ? toString(*o.precision) : "declared"};
            };
            auto crashed = [&](const std::string& validator, const ChildOutcome& out) {
                const std::string precision = o.precision ? toString(*o.precision) : declared.precision;
                return crashResult({validator, declared.name, preset, o.tier,
                                    reproduceCommand(declared.name, preset, validator,
                                                     o.seed.value_or(caseSeed(validator, declared.name, preset)), o.tier,
                                                     o.plugin.string(), o.precision ? precision : ""),
                                    precision},
                                   out);
            };
            // A hang in create() would hang every validator after it the same way: they all fail
            // on this one timeout rather than each wait out its own.
            auto hungCreating = [](const ChildOutcome& out) {
                return out.kind == ChildOutcome::Kind::TimedOut && std::string(out.lastCall.function) == "create";
            };
            const std::vector<ValidationResult> done = runValidatorsIsolated(
                validators, argv, o.timeout, "plugin worker for " + declared.name + "/" + preset, crashed, hungCreating);
            results.insert(results.end(), done.begin(), done.end());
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
        const std::string precisionText = argv[8];
        runValidatorsInWorker(*entry, argv[4], argv[5], argv[6], argv[7], precisionText, [&](ValidationResult& r, Tier tier) {
            r.reproduce = reproduceCommand(entry->info.name, r.preset, r.validator, r.seed, tier, argv[2],
                                           precisionText == "declared" ? "" : precisionText);
        });
        return 0;
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 2;
    }
}

}  // namespace shadecheck::runner
