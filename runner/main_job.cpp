#include "runner/main_job.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ostream>

#include "io/atomic_file.h"
#include "report/trade_document.h"
#include "runner/install_layout.h"
#include "runner/outputs.h"
#include "runner/run_cases.h"
#include "runner/scene_compare.h"

namespace shadecheck::runner {

namespace fs = std::filesystem;

int runReport(const ReportOptions& options, std::ostream& out, std::ostream& err) {
    Tier tier = Tier::Quick;
    std::optional<Shard> shard;
    const auto badUsage = exitCodeIfItThrows("shadecheck report", err, [&] {
        tier = tierOption(options.tier);
        shard = shardOption(options.shard);
    });
    if (badUsage) return *badUsage;
    std::string tradeJson;
    if (!options.trade.empty()) {
        const auto refused =
            exitCodeIfItThrows("shadecheck report: --trade", err, [&] { tradeJson = readTradeDocument(options.trade); });
        if (refused) return *refused;
    }
    const std::vector<fs::path> inputs{options.trade, options.references.empty() ? defaultReferencesDir() : options.references};
    if (auto refused = refusedOutputs({.html = options.out}, inputs, err, "shadecheck report")) return *refused;
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    auto cases = selectBuiltinCases({}, error);
    std::vector<SuiteCase> all = *cases;
    std::vector<SuiteCase> mine = shardCases(all, *shard);
    out << "validating " << mine.size() << " cases (" << builtinModels().size() << " models, every preset, "
        << allValidators().size() << " validators, " << toString(tier) << " tier)\n";
    std::vector<ValidationResult> results = runCases(mine, tier, options.seed, std::nullopt, err, progressWanted());

    std::vector<ReportImage> images;
    std::vector<std::string> sceneKeys;
    fs::path parent = options.out.parent_path().empty() ? fs::path(".") : options.out.parent_path();
    fs::path work = parent / (".shadecheck-work-" + std::to_string(::getpid()));
    if (options.scenes) {
        fs::path references = options.references.empty() ? defaultReferencesDir() : options.references;
        fs::path tool = options.sceneTool.empty() ? defaultSceneTool() : options.sceneTool;
        std::vector<SceneInput> scenes = referenceScenes(references);
        for (const SceneInput& s : scenes) sceneKeys.push_back(sceneCaseKey(s));
        // Scenes continue the case numbering after the validator cases, so shards split them too.
        std::vector<SceneInput> myScenes;
        for (std::size_t k = 0; k < scenes.size(); ++k)
            if (shard->owns(all.size() + k)) myScenes.push_back(scenes[k]);
        out << "comparing " << myScenes.size() << " reference scenes with POV-Ray's renders\n";
        for (auto& run : compareScenes(myScenes, tool, work)) {
            results.push_back(run.result);
            images.insert(images.end(), run.images.begin(), run.images.end());
        }
    }
    double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    Report report = makeReport(std::move(results), tier, options.seed.value_or(0), *shard, wall, enumerationOfCases(all, sceneKeys));
    const auto unwritten = exitCodeIfItThrows("shadecheck report", err, [&] {
        // The HTML folder (with report.json) is swapped in whole; then junit.xml and summary.md.
        writeOutputs(report, {{}, {}, {}, options.out}, images, tradeJson);
        writeOutputs(report, {{}, options.out / "junit.xml", options.out / "summary.md", {}});
    });
    fs::remove_all(work);
    if (unwritten) return *unwritten;
    VerdictCounts c = countVerdicts(report.results);
    out << c.total() << " results: " << c.pass << " pass, " << c.expectedFailure << " expected failures, "
        << c.unexpectedPass << " unexpected passes, " << c.fail << " failures, " << c.error << " errors\n"
        << "report: " << (options.out / "index.html").string() << " (also report.json, junit.xml, summary.md)\n";
    return exitCodeFor(report.results);
}

}  // namespace shadecheck::runner
