#include "validators/suite.h"

#include <exception>
#include <sstream>

#include "io/command_line.h"
#include "models/rng.h"
#include "validators/energy.h"
#include "validators/finiteness.h"
#include "validators/furnace.h"
#include "validators/isotropy.h"
#include "validators/reciprocity.h"
#include "validators/sampling.h"
#include "validators/stability.h"

namespace shadecheck {

const std::vector<ValidatorSpec>& allValidators() {
    static const std::vector<ValidatorSpec> validators = {
        {"reciprocity", "f(wi, wo) = f(wo, wi)", false, validateReciprocity},
        {"energy", "directional albedo <= 1 from normal to grazing", true, validateEnergy},
        {"furnace", "lossless presets reflect everything; others report their loss", true, validateFurnace},
        {"finiteness", "f, pdf and samples finite and non-negative everywhere", false, validateFiniteness},
        {"isotropy", "f invariant under rotation about the normal (or shown anisotropic)", false, validateIsotropy},
        {"sampling", "sample() follows pdf() (chi-square) and agrees with eval", true, validateSampling},
        {"stability", "finite at the extremes in every precision; float ULP error", false, validateStability},
    };
    return validators;
}

const ValidatorSpec* findValidator(std::string_view name) {
    for (const auto& v : allValidators())
        if (v.name == name) return &v;
    return nullptr;
}

std::string SuiteCase::name() const { return model->info.name + "/" + preset->name + "/" + validator->name; }

std::vector<SuiteCase> enumerateCases(const std::vector<ModelEntry>& models) {
    std::vector<SuiteCase> cases;
    for (const auto& m : models)
        for (const auto& p : m.presets)
            for (const auto& v : allValidators()) cases.push_back({&m, &p, &v});
    return cases;
}

std::uint64_t caseSeed(std::string_view validator, std::string_view model, std::string_view preset) {
    return hashCombine(hashCombine(hashString(validator), hashString(model)), hashString(preset));
}

std::string reproduceCommand(std::string_view model, std::string_view preset, std::string_view validator,
                             std::uint64_t seed, Tier tier, std::string_view plugin, std::string_view precision) {
    return CommandLine("shadecheck")
        .arg("validate")
        .optionIfGiven("--plugin", plugin)
        .option("--model", model)
        .option("--preset", preset)
        .option("--validator", validator)
        .option("--seed", std::to_string(seed))
        .option("--tier", toString(tier))
        .optionIfGiven("--precision", precision)
        .text();
}

namespace {

ValidationResult runOnce(const ValidatorSpec& validator, const ModelHandle& handle, const ValidatorConfig& config) {
    try {
        return validator.run(handle, config);
    } catch (const std::exception& e) {
        ValidationResult r;
        r.verdict = Verdict::Error;
        r.message = e.what();
        return r;
    }
}

RunRecord record(const ValidationResult& r, std::uint64_t seed) {
    std::ostringstream s;
    s << toString(r.verdict) << ": " << r.figureName << " = " << r.figure;
    return {seed, r.samples, r.figure, r.holds, s.str()};
}

}  // namespace

ValidationResult runValidator(const ValidatorSpec& validator, const ModelHandle& handle, const Preset& preset,
                              std::string_view model, Tier tier, std::uint64_t seed, bool strict) {
    ValidatorConfig config{tier, seed, 1.0, preset.lossless, strict};
    ValidationResult result = runOnce(validator, handle, config);
    if (validator.statistical && result.verdict == Verdict::Fail && result.statisticalFailure) {
        // The re-run rule: ten times the samples and a fresh seed; the second run decides.
        ValidatorConfig again = config;
        again.sampleScale = 10.0;
        again.seed = hashCombine(seed, hashString("re-run"));
        ValidationResult second = runOnce(validator, handle, again);
        second.runs = {record(result, config.seed), record(second, again.seed)};
        for (const auto& note : result.notes) second.notes.push_back("first run: " + note);
        second.notes.insert(second.notes.begin(), "first run failed (" + record(result, config.seed).summary +
                                                      "); re-run with 10x samples and seed " +
                                                      std::to_string(again.seed) + " decides");
        result = std::move(second);
    }
    result.validator = validator.name;
    result.model = std::string(model);
    result.preset = preset.name;
    result.worst.parameters = preset.values.toString();
    result.seed = seed;
    result.tier = toString(tier);
    result.precision = toString(handle.precision());
    const DeclaredPrecision precision = handle.precision();
    result.reproduce = reproduceCommand(model, preset.name, validator.name, seed, tier, {},
                                        precision == DeclaredPrecision::Float64 ? "" : toString(precision));
    return result;
}

ValidationResult runCase(const SuiteCase& c, Tier tier, std::optional<std::uint64_t> seed,
                         std::optional<DeclaredPrecision> precision) {
    ModelHandle handle = c.model->create(c.preset->values);
    if (precision) handle = handle.judgedAt(*precision);
    return runCase(c, handle, tier, seed);
}

ValidationResult runCase(const SuiteCase& c, const ModelHandle& handle, Tier tier, std::optional<std::uint64_t> seed) {
    std::uint64_t s = seed ? *seed : caseSeed(c.validator->name, c.model->info.name, c.preset->name);
    return runValidator(*c.validator, handle, *c.preset, c.model->info.name, tier, s, c.preset->name == "typical");
}

}  // namespace shadecheck
