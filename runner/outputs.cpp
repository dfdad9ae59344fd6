#include "runner/outputs.h"

#include <set>

#include "io/atomic_file.h"
#include "models/registry.h"
#include "report/json_report.h"
#include "report/junit_report.h"
#include "report/markdown_report.h"

namespace shadecheck::runner {

Report makeReport(std::vector<ValidationResult> results, Tier tier, std::uint64_t seed, const Shard& shard,
                  double wallSeconds, const Enumeration& enumeration) {
    Report report;
    report.meta.tier = toString(tier);
    report.meta.seed = seed;
    report.meta.shard = shard.text();
    report.meta.createdAt = utcTimestamp();
    report.meta.wallSeconds = wallSeconds;
    report.meta.build = buildInfo();
    report.meta.machine = machineInfo();
    report.meta.enumerationCases = enumeration.cases;
    report.meta.enumerationDigest = enumeration.digest;
    report.results = std::move(results);
    return report;
}

Enumeration enumerationOfCases(const std::vector<SuiteCase>& cases, const std::vector<std::string>& more) {
    std::vector<std::string> keys = more;
    for (const SuiteCase& c : cases) keys.push_back(c.name());
    return shadecheck::enumerationOf(std::move(keys));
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

void checkOutputs(const OutputOptions& o, const std::vector<std::filesystem::path>& inputs) {
    for (const auto* file : {&o.json, &o.junit, &o.markdown}) {
        if (file->empty()) continue;
        checkReplaceable(*file, Replaced::File);
        checkNotAnInput(*file, inputs);
    }
    if (!o.html.empty()) {
        checkHtmlReportReplaceable(o.html);
        checkNotAnInput(o.html, inputs);
    }
}

std::optional<int> refusedOutputs(const OutputOptions& options, const std::vector<std::filesystem::path>& inputs,
                                  std::ostream& err, std::string_view command) {
    try {
        checkOutputs(options, inputs);
        return std::nullopt;
    } catch (const OutputRefused& e) {
        err << command << ": " << e.what() << "\n";
        return 2;
    }
}

void writeOutputs(const Report& report, const OutputOptions& o, const std::vector<ReportImage>& images,
                  const std::string& tradeJson) {
    std::string failures;
    bool allRefused = true;
    auto attempt = [&](const std::filesystem::path& path, auto&& write) {
        if (path.empty()) return;
        try {
            write();
        } catch (const FileWriteError& e) {
            failures += failures.empty() ? e.what() : std::string("; ") + e.what();
            allRefused = allRefused && exitCodeOf(e) == 2;
        }
    };
    attempt(o.json, [&] { writeFileAtomically(o.json, toJsonText(report)); });
    attempt(o.junit, [&] { writeFileAtomically(o.junit, toJUnitXml(report)); });
    attempt(o.markdown, [&] { writeFileAtomically(o.markdown, toMarkdown(report)); });
    attempt(o.html, [&] {
        writeHtmlReport({report, lobesFor(report.results), images, defaultReportAssetsDir(), tradeJson}, o.html);
    });
    if (failures.empty()) return;
    if (allRefused) throw OutputRefused(failures);
    throw FileWriteError(failures);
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

}  // namespace shadecheck::runner
