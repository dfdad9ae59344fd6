#include "report/markdown_report.h"

#include <map>
#include <set>
#include <sstream>

namespace shadecheck {
namespace {

// One mark per verdict; the worst verdict of a (model, validator) cell over its presets wins.
int severity(Verdict v) {
    switch (v) {
        case Verdict::Pass: return 0;
        case Verdict::ExpectedFailure: return 1;
        case Verdict::UnexpectedPass: return 2;
        case Verdict::Fail: return 3;
        case Verdict::Error: return 4;
    }
    return 4;
}

const char* mark(Verdict v) {
    switch (v) {
        case Verdict::Pass: return "pass";
        case Verdict::ExpectedFailure: return "xfail";
        case Verdict::UnexpectedPass: return "**xpass**";
        case Verdict::Fail: return "**FAIL**";
        case Verdict::Error: return "**ERROR**";
    }
    return "?";
}

std::string cell(const std::string& text) {
    std::string out;
    for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

}  // namespace

std::string toMarkdown(const Report& report) {
    VerdictCounts c = countVerdicts(report.results);
    std::ostringstream md;
    md << "# shadecheck: " << (c.fail + c.error == 0 ? "all verdicts as expected" : "verdicts failed") << "\n\n";
    md << c.total() << " results (tier " << report.meta.tier << ", seed " << report.meta.seed << ", shard "
       << report.meta.shard << "): " << c.pass << " pass, " << c.expectedFailure << " expected failures, "
       << c.unexpectedPass << " unexpected passes, " << c.fail << " failures, " << c.error << " errors.\n\n";

    std::set<std::string> validators;
    std::map<std::string, std::map<std::string, Verdict>> table;
    for (const auto& r : report.results) {
        validators.insert(r.validator);
        auto [it, inserted] = table[r.model].try_emplace(r.validator, r.verdict);
        if (!inserted && severity(r.verdict) > severity(it->second)) it->second = r.verdict;
    }
    md << "| model |";
    for (const auto& v : validators) md << " " << cell(v) << " |";
    md << "\n|---|";
    for (std::size_t i = 0; i < validators.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& [model, row] : table) {
        md << "| " << cell(model) << " |";
        for (const auto& v : validators) {
            auto it = row.find(v);
            md << " " << (it == row.end() ? "" : mark(it->second)) << " |";
        }
        md << "\n";
    }

    bool anyFailure = false;
    for (const auto& r : report.results) {
        if (r.verdict != Verdict::Fail && r.verdict != Verdict::Error) continue;
        if (!anyFailure) md << "\n## Failures\n\n";
        anyFailure = true;
        md << "- **" << cell(r.model) << "** / " << cell(r.preset) << " / " << cell(r.validator) << ": " << r.figureName
           << " = " << r.figure << " (threshold " << r.thresholdText << ", judged at " << r.precision << ")";
        if (!r.worst.what.empty()) md << "; worst: " << r.worst.what;
        if (!r.message.empty()) md << "; " << r.message;
        md << "\n  `" << r.reproduce << "`\n";
    }
    md << "\n" << report.meta.build.compiler << ", commit " << report.meta.build.commit << ", " << report.meta.machine.cpu
       << " (" << report.meta.machine.hardwareThreads << " threads";
    if (!report.meta.machine.isa.empty())
        md << "; instruction set " << report.meta.machine.isa << ", the CPU allows " << report.meta.machine.nativeIsa;
    md << ")\n";
    return md.str();
}

}  // namespace shadecheck
