#include "runner/run_cases.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <ostream>
#include <set>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "runner/simd_handle.h"

namespace shadecheck::runner {
namespace {

std::string names(const std::vector<std::string>& list) {
    std::string s;
    for (const auto& n : list) s += (s.empty() ? "" : ", ") + n;
    return s;
}

}  // namespace

Tier tierOption(const std::string& text) {
    Tier tier = Tier::Quick;
    if (!parseTier(text, tier)) throw std::invalid_argument("--tier: unknown tier '" + text + "' (expected quick or full)");
    return tier;
}

Shard shardOption(const std::string& text) {
    std::string error;
    const std::optional<Shard> shard = resolveShard(text, error);
    if (!shard) throw std::invalid_argument(error);
    return *shard;
}

std::optional<std::vector<SuiteCase>> selectBuiltinCases(const Selection& selection, std::string& error) {
    return selectCases(builtinModels(), "built-in model", selection, error);
}

std::optional<std::vector<SuiteCase>> selectCases(const std::vector<ModelEntry>& all, const std::string& kind,
                                                  const Selection& selection, std::string& error) {
    std::vector<const ModelEntry*> models;
    for (const auto& m : all)
        if (selection.model.empty() || m.info.name == selection.model) models.push_back(&m);
    if (models.empty()) {
        std::vector<std::string> known;
        for (const auto& e : all) known.push_back(e.info.name);
        error = "--model: no " + kind + " is named '" + selection.model + "' (known: " + names(known) + ")";
        return std::nullopt;
    }
    if (!selection.tag.empty()) {
        std::erase_if(models, [&](const ModelEntry* m) {
            return std::find(m->info.tags.begin(), m->info.tags.end(), selection.tag) == m->info.tags.end();
        });
        if (models.empty()) {
            std::set<std::string> known;
            for (const auto& e : all) known.insert(e.info.tags.begin(), e.info.tags.end());
            error = "--tag: no " + (selection.model.empty() ? kind : "model '" + selection.model + "'") +
                    " carries the tag '" + selection.tag + "' (known tags: " +
                    names(std::vector<std::string>(known.begin(), known.end())) + ")";
            return std::nullopt;
        }
    }
    std::vector<const ValidatorSpec*> validators;
    if (selection.validator.empty()) {
        for (const auto& v : allValidators()) validators.push_back(&v);
    } else if (const ValidatorSpec* v = findValidator(selection.validator)) {
        validators.push_back(v);
    } else {
        std::vector<std::string> known;
        for (const auto& spec : allValidators()) known.push_back(spec.name);
        error = "--validator: no validator is named '" + selection.validator + "' (known: " + names(known) + ")";
        return std::nullopt;
    }
    std::vector<SuiteCase> cases;
    for (const ModelEntry* m : models) {
        std::vector<const Preset*> presets;
        if (selection.preset.empty()) {
            for (const auto& p : m->presets) presets.push_back(&p);
        } else if (const Preset* p = m->findPreset(selection.preset)) {
            presets.push_back(p);
        } else {
            std::vector<std::string> known;
            for (const auto& q : m->presets) known.push_back(q.name);
            error = "--preset: model '" + m->info.name + "' has no preset '" + selection.preset + "' (known: " +
                    names(known) + ")";
            return std::nullopt;
        }
        for (const Preset* p : presets)
            for (const ValidatorSpec* v : validators) cases.push_back({m, p, v});
    }
    return cases;
}

std::vector<SuiteCase> shardCases(const std::vector<SuiteCase>& cases, const Shard& shard) {
    std::vector<SuiteCase> mine;
    for (std::size_t k = 0; k < cases.size(); ++k)
        if (shard.owns(k)) mine.push_back(cases[k]);
    return mine;
}

bool progressWanted() { return ::isatty(STDERR_FILENO) && std::getenv("CI") == nullptr; }

std::vector<ValidationResult> runCases(const std::vector<SuiteCase>& cases, Tier tier,
                                       std::optional<std::uint64_t> seed, std::optional<DeclaredPrecision> precision,
                                       std::ostream& progress, bool terminal) {
    std::vector<ValidationResult> results(cases.size());
    std::atomic<std::size_t> done{0};
    std::mutex printing;
    const auto start = std::chrono::steady_clock::now();
    tbb::parallel_for(std::size_t(0), cases.size(), [&](std::size_t i) {
        ModelHandle handle = cases[i].model->create(cases[i].preset->values);
        if (precision) handle = handle.judgedAt(*precision);
        // A built-in model's float32 batches run on its SIMD kernel, as in the batch benchmarks.
        handle = withSimdBatches(*cases[i].model, std::move(handle));
        results[i] = runCase(cases[i], handle, tier, seed);
        std::size_t finished = ++done;
        if (!terminal) return;
        std::lock_guard lock(printing);
        double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        double estimate = elapsed / static_cast<double>(finished) * static_cast<double>(cases.size() - finished);
        char line[160];
        std::snprintf(line, sizeof line, "\r  case %zu of %zu, %.0f s elapsed, about %.0f s left   ", finished,
                      cases.size(), elapsed, estimate);
        progress << line << std::flush;
    });
    if (terminal && !cases.empty()) progress << "\n";
    return results;
}

}  // namespace shadecheck::runner
