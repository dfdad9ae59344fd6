#include "runner/isolated_validators.h"

#include <sstream>
#include <stdexcept>

#include "report/json_report.h"
#include "validators/suite.h"

namespace shadecheck::runner {

std::vector<ValidationResult> runValidatorsIsolated(std::vector<std::string> remaining, const WorkerArguments& argv,
                                                    std::chrono::milliseconds timeout, const std::string& source,
                                                    const CrashVerdict& crashed,
                                                    const std::function<bool(const ChildOutcome&)>& failsAll) {
    std::vector<ValidationResult> results;
    while (!remaining.empty()) {
        std::string list;
        for (const auto& v : remaining) list += (list.empty() ? "" : ",") + v;
        const ChildOutcome out = runIsolated(argv(list), timeout);
        std::size_t done = 0;
        for (const auto& line : out.protocolLines()) {
            if (done == remaining.size()) break;  // one line per validator asked for, no more
            results.push_back(parseResultJsonLine(line, source));
            ++done;
        }
        remaining.erase(remaining.begin(), remaining.begin() + static_cast<std::ptrdiff_t>(done));
        if (remaining.empty()) break;
        // The validator it was running when it died, or when it exited early (code that calls
        // exit(0) ends the child as surely as a crash), fails: a result is never lost because the
        // process ended well.
        const std::size_t failed = failsAll && failsAll(out) ? remaining.size() : 1;
        for (std::size_t k = 0; k < failed; ++k) results.push_back(crashed(remaining[k], out));
        remaining.erase(remaining.begin(), remaining.begin() + static_cast<std::ptrdiff_t>(failed));
    }
    return results;
}

void runValidatorsInWorker(const ModelEntry& model, const std::string& presetName, const std::string& validators,
                           const std::string& tierText, const std::string& seedText, const std::string& precisionText,
                           const std::function<void(ValidationResult&, Tier)>& finish) {
    const Preset* preset = model.findPreset(presetName);
    if (!preset) throw std::invalid_argument("model '" + model.info.name + "' has no preset '" + presetName + "'");
    Tier tier = Tier::Quick;
    if (!parseTier(tierText, tier)) throw std::invalid_argument("unknown tier '" + tierText + "'");
    ModelHandle handle = model.create(preset->values);
    if (precisionText != "declared") {
        const auto precision = parseDeclaredPrecision(precisionText);
        if (!precision) throw std::invalid_argument("unknown precision '" + precisionText + "'");
        handle = handle.judgedAt(*precision);
    }
    std::stringstream names(validators);
    for (std::string name; std::getline(names, name, ',');) {
        const ValidatorSpec* spec = findValidator(name);
        if (!spec) throw std::invalid_argument("unknown validator '" + name + "'");
        const std::uint64_t seed =
            seedText != "derived" ? std::stoull(seedText) : caseSeed(name, model.info.name, preset->name);
        ValidationResult r = runValidator(*spec, handle, *preset, model.info.name, tier, seed, preset->name == "typical");
        finish(r, tier);
        writeProtocolLine(resultToJsonLine(r));
    }
}

}  // namespace shadecheck::runner
