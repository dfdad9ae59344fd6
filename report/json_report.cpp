#include "report/json_report.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/json_duplicate_keys.h"
#include "io/read_file.h"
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

// A value for an error message: its JSON type and its text, cut short if long.
std::string describe(const json& v) {
    constexpr std::size_t kShown = 60;
    std::string text = v.dump();
    if (text.size() > kShown) text = text.substr(0, kShown) + "...";
    return std::string(v.type_name()) + " " + text;
}

// Parses `text`, or throws naming the source, the byte offset (counted from 0, where the parser
// stopped) and what the parser expected there. An empty text gets its own message.
json parseOrFail(std::string_view text, const std::string& sourceName) {
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
        throw ReportFormatError(sourceName + ": not valid JSON: the file is empty (expected a shadecheck report object)");
    try {
        json parsed = json::parse(text);
        if (const auto duplicate = firstDuplicateKey(text))
            throw ReportFormatError(sourceName + ": " + *duplicate + kDuplicateKeyProblem);
        return parsed;
    } catch (const json::parse_error& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: ...";
        // drop the library's tag, keep the line, column and expectation. e.byte counts from 1.
        std::string what = e.what();
        const std::size_t tag = what.find("] ");
        if (tag != std::string::npos) what = what.substr(tag + 2);
        const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
        const std::string truncated = offset + 1 >= text.size() ? " (the file ends early: truncated?)" : "";
        throw ReportFormatError(sourceName + ": not valid JSON at byte " + std::to_string(offset) + " of " +
                                std::to_string(text.size()) + truncated + ": " + what);
    }
}

// Reads fields with the file and JSON pointer in every error.
class Reader {
public:
    explicit Reader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const json::json_pointer& at, const std::string& problem) const {
        throw ReportFormatError(source_ + ": " + (at.empty() ? std::string("/") : at.to_string()) + ": " + problem);
    }

    const json& field(const json& object, const json::json_pointer& at, const std::string& key) const {
        if (!object.is_object()) fail(at, "expected an object, got " + describe(object));
        auto it = object.find(key);
        if (it == object.end()) fail(at, "missing field '" + key + "'");
        return *it;
    }

    std::string string(const json& object, const json::json_pointer& at, const std::string& key) const {
        const json& v = field(object, at, key);
        if (!v.is_string()) fail(at / key, "expected a string, got " + describe(v));
        return v.get<std::string>();
    }

    bool boolean(const json& object, const json::json_pointer& at, const std::string& key) const {
        const json& v = field(object, at, key);
        if (!v.is_boolean()) fail(at / key, "expected true or false, got " + describe(v));
        return v.get<bool>();
    }

    std::uint64_t unsignedInt(const json& object, const json::json_pointer& at, const std::string& key) const {
        const json& v = field(object, at, key);
        if (!v.is_number_unsigned()) fail(at / key, "expected a non-negative integer, got " + describe(v));
        return v.get<std::uint64_t>();
    }

    double real(const json& v, const json::json_pointer& at) const {
        if (v.is_number()) return v.get<double>();
        if (v == "nan") return std::nan("");
        if (v == "inf") return HUGE_VAL;
        if (v == "-inf") return -HUGE_VAL;
        fail(at, "expected a number, got " + describe(v));
    }

    double real(const json& object, const json::json_pointer& at, const std::string& key) const {
        return real(field(object, at, key), at / key);
    }

    const json& array(const json& object, const json::json_pointer& at, const std::string& key) const {
        const json& v = field(object, at, key);
        if (!v.is_array()) fail(at / key, "expected an array, got " + describe(v));
        return v;
    }

    std::vector<double> reals(const json& object, const json::json_pointer& at, const std::string& key) const {
        std::vector<double> out;
        const json& a = array(object, at, key);
        for (std::size_t i = 0; i < a.size(); ++i) out.push_back(real(a[i], at / key / i));
        return out;
    }

    Vec3<double> vec(const json& object, const json::json_pointer& at, const std::string& key) const {
        std::vector<double> v = reals(object, at, key);
        if (v.size() != 3) fail(at / key, "expected 3 numbers, got " + std::to_string(v.size()));
        return {v[0], v[1], v[2]};
    }

private:
    std::string source_;
};

Verdict parseVerdict(const Reader& reader, const std::string& text, const json::json_pointer& at) {
    for (Verdict v : {Verdict::Pass, Verdict::Fail, Verdict::ExpectedFailure, Verdict::UnexpectedPass, Verdict::Error})
        if (text == toString(v)) return v;
    reader.fail(at, "unknown verdict '" + text + "'");
}

ValidationResult resultFromJson(const Reader& in, const json& j, const json::json_pointer& at) {
    ValidationResult r;
    r.validator = in.string(j, at, "validator");
    r.model = in.string(j, at, "model");
    r.preset = in.string(j, at, "preset");
    r.verdict = parseVerdict(in, in.string(j, at, "verdict"), at / "verdict");
    r.claimed = in.boolean(j, at, "claimed");
    r.holds = in.boolean(j, at, "holds");
    r.statisticalFailure = in.boolean(j, at, "statisticalFailure");
    r.figureName = in.string(j, at, "figureName");
    r.figure = in.real(j, at, "figure");
    r.threshold = in.real(j, at, "threshold");
    r.thresholdText = in.string(j, at, "thresholdText");
    const json& worst = in.field(j, at, "worst");
    r.worst.wi = in.vec(worst, at / "worst", "wi");
    r.worst.wo = in.vec(worst, at / "worst", "wo");
    r.worst.parameters = in.string(worst, at / "worst", "parameters");
    r.worst.what = in.string(worst, at / "worst", "what");
    r.seed = in.unsignedInt(j, at, "seed");
    r.samples = in.unsignedInt(j, at, "samples");
    r.tier = in.string(j, at, "tier");
    r.reproduce = in.string(j, at, "reproduce");
    r.message = in.string(j, at, "message");
    const json& measures = in.array(j, at, "measures");
    for (std::size_t i = 0; i < measures.size(); ++i)
        r.measures.push_back({in.string(measures[i], at / "measures" / i, "name"),
                              in.real(measures[i], at / "measures" / i, "value")});
    const json& curves = in.array(j, at, "curves");
    for (std::size_t i = 0; i < curves.size(); ++i) {
        auto here = at / "curves" / i;
        Curve c;
        c.name = in.string(curves[i], here, "name");
        c.xLabel = in.string(curves[i], here, "xLabel");
        c.yLabel = in.string(curves[i], here, "yLabel");
        c.x = in.reals(curves[i], here, "x");
        c.y = in.reals(curves[i], here, "y");
        if (curves[i].contains("lower")) {
            c.lower = in.reals(curves[i], here, "lower");
            c.upper = in.reals(curves[i], here, "upper");
        }
        if (c.x.size() != c.y.size()) in.fail(here, "x and y have different lengths");
        r.curves.push_back(std::move(c));
    }
    const json& notes = in.array(j, at, "notes");
    for (std::size_t i = 0; i < notes.size(); ++i) {
        if (!notes[i].is_string()) in.fail(at / "notes" / i, "expected a string, got " + describe(notes[i]));
        r.notes.push_back(notes[i].get<std::string>());
    }
    const json& runs = in.array(j, at, "runs");
    for (std::size_t i = 0; i < runs.size(); ++i) {
        auto here = at / "runs" / i;
        r.runs.push_back({in.unsignedInt(runs[i], here, "seed"), in.unsignedInt(runs[i], here, "samples"),
                          in.real(runs[i], here, "figure"), in.boolean(runs[i], here, "holds"),
                          in.string(runs[i], here, "summary")});
    }
    return r;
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
    const json j = parseOrFail(text, sourceName);
    Reader in(sourceName);
    json::json_pointer root;
    if (in.string(j, root, "schema") != "shadecheck-report") in.fail(root / "schema", "not a shadecheck report");
    const json& version = in.field(j, root, "schemaVersion");
    if (version != kReportSchemaVersion)
        in.fail(root / "schemaVersion", "schema version " + version.dump() + " is not the supported version " +
                                            std::to_string(kReportSchemaVersion));
    Report report;
    ReportMetadata& m = report.meta;
    m.tool = in.string(j, root, "tool");
    m.tier = in.string(j, root, "tier");
    m.seed = in.unsignedInt(j, root, "seed");
    m.shard = in.string(j, root, "shard");
    m.createdAt = in.string(j, root, "createdAt");
    m.wallSeconds = in.real(j, root, "wallSeconds");
    const json& build = in.field(j, root, "build");
    m.build = {in.string(build, root / "build", "version"), in.string(build, root / "build", "compiler"),
               in.string(build, root / "build", "flags"), in.string(build, root / "build", "buildType"),
               in.string(build, root / "build", "commit")};
    const json& machine = in.field(j, root, "machine");
    m.machine.cpu = in.string(machine, root / "machine", "cpu");
    m.machine.hardwareThreads = static_cast<unsigned>(in.unsignedInt(machine, root / "machine", "hardwareThreads"));
    m.machine.os = in.string(machine, root / "machine", "os");
    if (j.contains("enumeration")) {  // reports of earlier versions lack it
        const json& enumeration = in.field(j, root, "enumeration");
        m.enumerationCases = in.unsignedInt(enumeration, root / "enumeration", "cases");
        m.enumerationDigest = in.string(enumeration, root / "enumeration", "digest");
    }
    // Reports written before the ISA was recorded lack both fields; they stay readable.
    if (machine.contains("isa")) m.machine.isa = in.string(machine, root / "machine", "isa");
    if (machine.contains("nativeIsa")) m.machine.nativeIsa = in.string(machine, root / "machine", "nativeIsa");
    const json& results = in.array(j, root, "results");
    for (std::size_t i = 0; i < results.size(); ++i)
        report.results.push_back(resultFromJson(in, results[i], root / "results" / i));
    // The summary must count the records: a report edited in one place and not the other is not
    // read as either.
    const json& summary = in.field(j, root, "summary");
    const VerdictCounts counts = countVerdicts(report.results);
    const std::pair<const char*, int> expected[] = {{"total", counts.total()},
                                                            {"pass", counts.pass},
                                                            {"fail", counts.fail},
                                                            {"expectedFailure", counts.expectedFailure},
                                                            {"unexpectedPass", counts.unexpectedPass},
                                                            {"error", counts.error}};
    for (const auto& [key, count] : expected) {
        const std::uint64_t stated = in.unsignedInt(summary, root / "summary", key);
        if (stated != static_cast<std::uint64_t>(count))
            in.fail(root / "summary" / key, "says " + std::to_string(stated) + ", but the results hold " +
                                                std::to_string(count) + " (the report was edited, or is damaged)");
    }
    return report;
}

std::string resultToJsonLine(const ValidationResult& result) { return resultToJson(result).dump(); }

ValidationResult parseResultJsonLine(std::string_view line, const std::string& sourceName) {
    const json j = parseOrFail(line, sourceName);
    return resultFromJson(Reader(sourceName), j, json::json_pointer());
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
