#include "report/json_report.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/json_reader.h"
#include "io/read_file.h"
#include "models/precision.h"
#include "report/build_info_json.h"

namespace shadecheck {
namespace {

using nlohmann::json;

// JSON has no NaN or infinity; a non-finite value is written as its name in a string.
json number(double v) {
    if (std::isfinite(v)) return v;
    return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

// A direction a plugin sampled may be NaN: written as number() writes it, never as null.
json vecToJson(const Vec3<double>& v) { return json::array({number(v.x), number(v.y), number(v.z)}); }

json curveToJson(const Curve& c) {
    json out{{"name", c.name}, {"xLabel", c.xLabel}, {"yLabel", c.yLabel}, {"x", json::array()}, {"y", json::array()}};
    for (double v : c.x) out["x"].push_back(number(v));
    for (double v : c.y) out["y"].push_back(number(v));
    if (!c.lower.empty()) {
        out["lower"] = json::array();
        out["upper"] = json::array();
        for (double v : c.lower) out["lower"].push_back(number(v));
        for (double v : c.upper) out["upper"].push_back(number(v));
    }
    return out;
}

json resultToJson(const ValidationResult& r) {
    json out{{"validator", r.validator},
             {"model", r.model},
             {"preset", r.preset},
             {"verdict", toString(r.verdict)},
             {"claimed", r.claimed},
             {"holds", r.holds},
             {"statisticalFailure", r.statisticalFailure},
             {"figureName", r.figureName},
             {"figure", number(r.figure)},
             {"threshold", number(r.threshold)},
             {"thresholdText", r.thresholdText},
             {"worst",
              {{"wi", vecToJson(r.worst.wi)},
               {"wo", vecToJson(r.worst.wo)},
               {"parameters", r.worst.parameters},
               {"what", r.worst.what}}},
             {"seed", r.seed},
             {"samples", r.samples},
             {"tier", r.tier},
             {"precision", r.precision},
             {"reproduce", r.reproduce},
             {"message", r.message},
             {"measures", json::array()},
             {"curves", json::array()},
             {"notes", r.notes},
             {"runs", json::array()}};
    for (const auto& m : r.measures) out["measures"].push_back({{"name", m.name}, {"value", number(m.value)}});
    for (const auto& c : r.curves) out["curves"].push_back(curveToJson(c));
    for (const auto& run : r.runs)
        out["runs"].push_back({{"seed", run.seed},
                               {"samples", run.samples},
                               {"figure", number(run.figure)},
                               {"holds", run.holds},
                               {"summary", run.summary}});
    return out;
}

std::vector<double> numbers(const JsonNode& array) {
    std::vector<double> out;
    for (std::size_t i = 0; i < array.arraySize(); ++i) out.push_back(array.at(i).numberOrNonFinite());
    return out;
}

Vec3<double> vec(const JsonNode& node) {
    const std::vector<double> v = numbers(node);
    if (v.size() != 3) node.fail("expected 3 numbers, got " + std::to_string(v.size()));
    return {v[0], v[1], v[2]};
}

Verdict verdict(const JsonNode& node) {
    const std::string text = node.string();
    for (Verdict v : {Verdict::Pass, Verdict::Fail, Verdict::ExpectedFailure, Verdict::UnexpectedPass, Verdict::Error})
        if (text == toString(v)) return v;
    node.fail("unknown verdict '" + text + "'");
}

ValidationResult resultFromJson(const JsonNode& j) {
    ValidationResult r;
    r.validator = j.at("validator").string();
    r.model = j.at("model").string();
    r.preset = j.at("preset").string();
    r.verdict = verdict(j.at("verdict"));
    r.claimed = j.at("claimed").boolean();
    r.holds = j.at("holds").boolean();
    r.statisticalFailure = j.at("statisticalFailure").boolean();
    r.figureName = j.at("figureName").string();
    r.figure = j.at("figure").numberOrNonFinite();
    r.threshold = j.at("threshold").numberOrNonFinite();
    r.thresholdText = j.at("thresholdText").string();
    const JsonNode worst = j.at("worst");
    r.worst.wi = vec(worst.at("wi"));
    r.worst.wo = vec(worst.at("wo"));
    r.worst.parameters = worst.at("parameters").string();
    r.worst.what = worst.at("what").string();
    r.seed = j.at("seed").unsignedInteger();
    r.samples = j.at("samples").unsignedInteger();
    r.tier = j.at("tier").string();
    if (j.has("precision")) {  // reports written before precisions were declared judged float64
        const JsonNode precision = j.at("precision");
        r.precision = precision.string();
        if (!parseDeclaredPrecision(r.precision))
            precision.fail("unknown precision '" + r.precision + "' (float64, float32 or float16)");
    }
    r.reproduce = j.at("reproduce").string();
    r.message = j.at("message").string();
    const JsonNode measures = j.at("measures");
    for (std::size_t i = 0; i < measures.arraySize(); ++i)
        r.measures.push_back({measures.at(i).at("name").string(), measures.at(i).at("value").numberOrNonFinite()});
    const JsonNode curves = j.at("curves");
    for (std::size_t i = 0; i < curves.arraySize(); ++i) {
        const JsonNode curve = curves.at(i);
        Curve c;
        c.name = curve.at("name").string();
        c.xLabel = curve.at("xLabel").string();
        c.yLabel = curve.at("yLabel").string();
        c.x = numbers(curve.at("x"));
        c.y = numbers(curve.at("y"));
        if (curve.has("lower")) {
            c.lower = numbers(curve.at("lower"));
            c.upper = numbers(curve.at("upper"));
        }
        if (c.x.size() != c.y.size()) curve.fail("x and y have different lengths");
        r.curves.push_back(std::move(c));
    }
    const JsonNode notes = j.at("notes");
    for (std::size_t i = 0; i < notes.arraySize(); ++i) r.notes.push_back(notes.at(i).string());
    const JsonNode runs = j.at("runs");
    for (std::size_t i = 0; i < runs.arraySize(); ++i) {
        const JsonNode run = runs.at(i);
        r.runs.push_back({run.at("seed").unsignedInteger(), run.at("samples").unsignedInteger(),
                          run.at("figure").numberOrNonFinite(), run.at("holds").boolean(), run.at("summary").string()});
    }
    return r;
}

// Reads a document with `read`, turning the reader's errors into ReportFormatError.
template <typename Read>
auto readReportDocument(std::string_view text, const std::string& sourceName, Read&& read) {
    try {
        const json document = parseJsonDocument(text, sourceName);
        return read(JsonNode(document, sourceName));
    } catch (const JsonInputError& e) {
        throw ReportFormatError(e.what());
    }
}

}  // namespace

std::string toJsonText(const Report& report) {
    const ReportMetadata& m = report.meta;
    VerdictCounts counts = countVerdicts(report.results);
    json out{{"schema", "shadecheck-report"},
             {"schemaVersion", kReportSchemaVersion},
             {"tool", m.tool},
             {"tier", m.tier},
             {"seed", m.seed},
             {"shard", m.shard},
             {"createdAt", m.createdAt},
             {"wallSeconds", m.wallSeconds},
             {"build", buildJson(m.build)},
             {"machine", machineJson(m.machine)},
             {"enumeration", {{"cases", m.enumerationCases}, {"digest", m.enumerationDigest}}},
             {"summary",
              {{"total", counts.total()},
               {"pass", counts.pass},
               {"fail", counts.fail},
               {"expectedFailure", counts.expectedFailure},
               {"unexpectedPass", counts.unexpectedPass},
               {"error", counts.error}}},
             {"results", json::array()}};
    for (const auto& r : report.results) out["results"].push_back(resultToJson(r));
    return out.dump(1) + "\n";
}

Report parseJsonReport(std::string_view text, const std::string& sourceName) {
    return readReportDocument(text, sourceName, [](const JsonNode& root) {
        if (root.at("schema").string() != "shadecheck-report") root.at("schema").fail("not a shadecheck report");
        const JsonNode version = root.at("schemaVersion");
        if (version.value() != kReportSchemaVersion)
            version.fail("schema version " + version.value().dump() + " is not the supported version " +
                         std::to_string(kReportSchemaVersion));
        Report report;
        ReportMetadata& m = report.meta;
        m.tool = root.at("tool").string();
        m.tier = root.at("tier").string();
        m.seed = root.at("seed").unsignedInteger();
        m.shard = root.at("shard").string();
        m.createdAt = root.at("createdAt").string();
        m.wallSeconds = root.at("wallSeconds").numberOrNonFinite();
        const JsonNode build = root.at("build");
        m.build = {build.at("version").string(), build.at("compiler").string(), build.at("flags").string(),
                   build.at("buildType").string(), build.at("commit").string()};
        const JsonNode machine = root.at("machine");
        m.machine.cpu = machine.at("cpu").string();
        m.machine.hardwareThreads = static_cast<unsigned>(machine.at("hardwareThreads").unsignedInteger());
        m.machine.os = machine.at("os").string();
        if (root.has("enumeration")) {  // reports of earlier versions lack it
            const JsonNode enumeration = root.at("enumeration");
            m.enumerationCases = enumeration.at("cases").unsignedInteger();
            m.enumerationDigest = enumeration.at("digest").string();
        }
        // Reports written before the ISA was recorded lack both fields; they stay readable.
        if (machine.has("isa")) m.machine.isa = machine.at("isa").string();
        if (machine.has("nativeIsa")) m.machine.nativeIsa = machine.at("nativeIsa").string();
        const JsonNode results = root.at("results");
        for (std::size_t i = 0; i < results.arraySize(); ++i) report.results.push_back(resultFromJson(results.at(i)));
        // The summary must count the records: a report edited in one place and not the other is
        // not read as either.
        const JsonNode summary = root.at("summary");
        const VerdictCounts counts = countVerdicts(report.results);
        const std::pair<const char*, int> expected[] = {{"total", counts.total()},
                                                        {"pass", counts.pass},
                                                        {"fail", counts.fail},
                                                        {"expectedFailure", counts.expectedFailure},
                                                        {"unexpectedPass", counts.unexpectedPass},
                                                        {"error", counts.error}};
        for (const auto& [key, count] : expected) {
            const JsonNode stated = summary.at(key);
            if (stated.unsignedInteger() != static_cast<std::uint64_t>(count))
                stated.fail("says " + std::to_string(stated.unsignedInteger()) + ", but the results hold " +
                            std::to_string(count) + " (the report was edited, or is damaged)");
        }
        return report;
    });
}

std::string resultToJsonLine(const ValidationResult& result) { return resultToJson(result).dump(); }

ValidationResult parseResultJsonLine(std::string_view line, const std::string& sourceName) {
    return readReportDocument(line, sourceName, [](const JsonNode& root) { return resultFromJson(root); });
}

Report readJsonReport(const std::filesystem::path& path) {
    std::string text;
    try {
        text = readFileWhole(path, kMaxReportFileBytes);
    } catch (const InputFileError& e) {
        throw ReportFormatError(std::string(e.what()) + " (expected a report file)");
    }
    return parseJsonReport(text, path.string());
}

}  // namespace shadecheck
