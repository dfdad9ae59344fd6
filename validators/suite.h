// The validation suite: every model × preset × validator as an independent case, with its seed
// derived from (validator, model, preset) so a case reproduces alone and a sharded run gives the
// same verdicts as a whole one, and the statistical re-run rule: a statistical failure is re-run
// once with ten times the samples and a fresh seed before it counts, both runs recorded.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "models/registry.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck {

struct ValidatorSpec {
    std::string name;
    std::string description;
    bool statistical = false;  // subject to the re-run rule
    ValidationResult (*run)(const ModelHandle&, const ValidatorConfig&) = nullptr;
};

// reciprocity, energy, furnace, finiteness, isotropy, sampling, stability.
const std::vector<ValidatorSpec>& allValidators();
const ValidatorSpec* findValidator(std::string_view name);

struct SuiteCase {
    const ModelEntry* model = nullptr;
    const Preset* preset = nullptr;
    const ValidatorSpec* validator = nullptr;
    std::string name() const;  // "model/preset/validator"
};

// Every (model, preset, validator) of `models`, in registry order.
std::vector<SuiteCase> enumerateCases(const std::vector<ModelEntry>& models);

// hashCombine over hashString of the validator, model and preset names.
std::uint64_t caseSeed(std::string_view validator, std::string_view model, std::string_view preset);

// The command that reproduces one case alone, shell-quoted; with `plugin`, the case of that
// plugin's model; with `precision` (float32, float16), judged at that precision.
std::string reproduceCommand(std::string_view model, std::string_view preset, std::string_view validator,
                             std::uint64_t seed, Tier tier, std::string_view plugin = {},
                             std::string_view precision = {});

// Runs one validator on one configured model, applying the re-run rule; catches exceptions
// from the model into an Error verdict. `model` and `preset` name the case in the record.
ValidationResult runValidator(const ValidatorSpec& validator, const ModelHandle& handle, const Preset& preset,
                              std::string_view model, Tier tier, std::uint64_t seed, bool strict);

// One case of the suite: the seed is caseSeed(...) unless `seed` is given; the model's float64
// instantiation unless `precision` names another (ModelHandle::judgedAt).
ValidationResult runCase(const SuiteCase& c, Tier tier, std::optional<std::uint64_t> seed = std::nullopt,
                         std::optional<DeclaredPrecision> precision = std::nullopt);

// The same on a handle the caller made of c.model at c.preset (in its precision).
ValidationResult runCase(const SuiteCase& c, const ModelHandle& handle, Tier tier,
                         std::optional<std::uint64_t> seed = std::nullopt);

}  // namespace shadecheck
