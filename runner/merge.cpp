#include "runner/merge.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>
#include <ostream>

#include "io/atomic_file.h"
#include "report/json_report.h"
#include "runner/outputs.h"
#include "runner/shard.h"

namespace shadecheck::runner {
Report mergeReports(const std::vector<std::filesystem::path>& files) {
    if (files.empty()) throw MergeError("no shard reports given");
    std::vector<Report> shards;
    for (const auto& f : files) shards.push_back(readJsonReport(f));
    const ReportMetadata& first = shards.front().meta;
    std::map<int, std::string> shardFiles;
    std::map<std::string, std::string> caseFiles;
    std::optional<std::pair<std::string, std::string>> precision;  // of the first record, and its file
    int count = 0;
    Report merged;
    merged.meta = first;
    merged.meta.wallSeconds = 0;
    for (std::size_t i = 0; i < shards.size(); ++i) {
        const ReportMetadata& m = shards[i].meta;
        const std::string file = files[i].string();
        auto differs = [&](const char* what, const std::string& a, const std::string& b) {
            if (a != b)
                throw MergeError(file + ": " + what + " '" + b + "' differs from '" + a + "' in " + files[0].string() +
                                 " (shards must come from one suite version, tier and seed)");
        };
        differs("commit", first.build.commit, m.build.commit);
        differs("shadecheck version", first.build.version, m.build.version);
        differs("tier", first.tier, m.tier);
        differs("seed", std::to_string(first.seed), std::to_string(m.seed));
        if (m.enumerationCases == 0 || m.enumerationDigest.empty())
            throw MergeError(file + ": the shard does not record the enumeration it belongs to (written by an earlier "
                                    "shadecheck?), so the merge cannot show that it covers the run");
        differs("enumeration", first.enumerationDigest, m.enumerationDigest);
        std::string error;
        std::optional<Shard> shard = parseShard(m.shard, error);
        if (!shard) throw MergeError(file + ": shard field: " + error);
        if (count == 0) count = shard->count;
        if (shard->count != count)
            throw MergeError(file + ": shard " + m.shard + " is one of " + std::to_string(shard->count) + ", but " +
                             files[0].string() + " is one of " + std::to_string(count));
        auto [it, fresh] = shardFiles.emplace(shard->index, file);
        if (!fresh) throw MergeError(file + ": shard " + m.shard + " was already given by " + it->second);
        for (std::size_t k = 0; k < shards[i].results.size(); ++k) {
            const ValidationResult& r = shards[i].results[k];
            if (!verdictFollowsFromTheRecord(r))
                throw MergeError(file + ": /results/" + std::to_string(k) + " (" + caseKey(r) + "): verdict " +
                                 toString(r.verdict) + " does not follow from claimed = " + (r.claimed ? "true" : "false") +
                                 ", holds = " + (r.holds ? "true" : "false") + " (the shard was edited, or is damaged)");
            // A verdict says what it means only at its precision: one run is judged at one.
            if (!precision) precision = {r.precision, file};
            if (r.precision != precision->first)
                throw MergeError(file + ": /results/" + std::to_string(k) + " (" + caseKey(r) + ") was judged at " +
                                 r.precision + ", but " + precision->second + " holds results judged at " +
                                 precision->first + " (shards must come from one run, at one --precision)");
            auto [c, added] = caseFiles.emplace(caseKey(r), file);
            if (!added) throw MergeError(file + ": case " + caseKey(r) + " is also in " + c->second);
            merged.results.push_back(r);
        }
        merged.meta.wallSeconds = std::max(merged.meta.wallSeconds, m.wallSeconds);
    }
    // The missing shards, the first few named: a shard of 1/1000000 must not give a 16 MB message.
    constexpr int kNamedMissing = 8;
    std::string missing;
    int missingCount = 0;
    for (int k = 0; k < count; ++k) {
        if (shardFiles.count(k)) continue;
        if (++missingCount <= kNamedMissing)
            missing += (missing.empty() ? "" : ", ") + std::to_string(k + 1) + "/" + std::to_string(count);
    }
    if (missingCount > kNamedMissing)
        missing += " and " + std::to_string(missingCount - kNamedMissing) + " more (" + std::to_string(missingCount) +
                   " of " + std::to_string(count) + " missing)";
    if (missingCount > 0)
        throw MergeError(std::string(missingCount == 1 ? "shard " : "shards ") + missing +
                         (missingCount == 1 ? " is" : " are") + " missing: the merged report would not cover the suite");
    // Every case of the enumeration, and nothing else: an emptied shard, one with results
    // removed or replaced, or shards of another selection do not merge.
    std::vector<std::string> keys;
    // The differential check's results ride with shard 1 outside the enumeration.
    for (const auto& r : merged.results)
        if (r.validator != "differential") keys.push_back(caseKey(r));
    const Enumeration covered = shadecheck::enumerationOf(keys);
    if (covered.cases != first.enumerationCases)
        throw MergeError("the shards hold " + std::to_string(covered.cases) + " cases, but the run they belong to has " +
                         std::to_string(first.enumerationCases) + " (a shard was emptied or results were removed)");
    if (covered.digest != first.enumerationDigest)
        throw MergeError("the shards hold " + std::to_string(covered.cases) +
                         " cases, but not the ones of the run they belong to (results were replaced, or the shards "
                         "come from different selections)");
    merged.meta.shard = "merged " + std::to_string(count) + " shards";
    return merged;
}

int runMerge(const std::vector<std::filesystem::path>& files, const std::filesystem::path& out, std::ostream& cout,
             std::ostream& err) {
    if (auto refused = refusedOutputs({.html = out}, files, err, "shadecheck report --merge")) return *refused;
    constexpr std::string_view kCommand = "shadecheck report --merge";
    Report merged;
    if (const auto refused = exitCodeIfItThrows(kCommand, err, [&] { merged = mergeReports(files); })) return *refused;
    const auto unwritten = exitCodeIfItThrows(kCommand, err, [&] {
        writeOutputs(merged, {{}, {}, {}, out});
        writeOutputs(merged, {{}, out / "junit.xml", out / "summary.md", {}});
    });
    if (unwritten) return *unwritten;
    VerdictCounts c = countVerdicts(merged.results);
    cout << "merged " << files.size() << " shards: " << c.total() << " results, " << c.fail << " failures, " << c.error
         << " errors\nreport: " << (out / "index.html").string() << "\n";
    return exitCodeFor(merged.results);
}

}  // namespace shadecheck::runner
