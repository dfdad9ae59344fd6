#include "cli/outputs.h"

#include <set>

#include "models/registry.h"
#include "io/atomic_file.h"
#include "report/json_report.h"
#include "report/junit_report.h"
#include "report/markdown_report.h"

namespace shadecheck::cli {

Report makeReport(std::vector<ValidationResult> results, Tier tier, std::uint64_t seed, const Shard& shard,
                  double wallSeconds) {
    Report report;
    report.meta.tier = toString(tier);
    report.meta.seed = seed;
    report.meta.shard = shard.text();
    report.meta.createdAt = utcTimestamp();
    report.meta.wallSeconds = wallSeconds;
    report.meta.build = buildInfo();
    report.meta.machine = machineInfo();
    report.results = std::move(results);
    return report;
}

std::vector<ModelLobes> lobesFor(const std::vector<ValidationResult>& results) {
    std::set<std::string> seen;
    std::vector<ModelLobes> lobes;
    for (const auto& r : results) {
        if (!seen.insert(r.model).second) continue;
        const ModelEntry* m = findModel(r.model);
        if (!m) continue;
        lobes.push_back(lobeSlices(m->create(m->presets.front().values), m->presets.front().name));
    }
    return lobes;
}

void writeOutputs(const Report& report, const OutputOptions& o, const std::vector<ReportImage>& images,
                  const std::string& tradeJson) {
    if (!o.json.empty()) writeFileAtomically(o.json, toJsonText(report));
    if (!o.junit.empty()) writeFileAtomically(o.junit, toJUnitXml(report));
    if (!o.markdown.empty()) writeFileAtomically(o.markdown, toMarkdown(report));
    if (!o.html.empty()) writeHtmlReport({report, lobesFor(report.results), images, defaultReportAssetsDir(), tradeJson}, o.html);
}

int exitCodeFor(const std::vector<ValidationResult>& results) {
    bool failed = false, error = false;
    for (const auto& r : results) {
        failed = failed || r.verdict == Verdict::Fail;
        error = error || r.verdict == Verdict::Error;
    }
    if (failed) return 1;
    return error ? 3 : 0;
}

}  // namespace shadecheck::cli
