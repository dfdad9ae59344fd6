// The trade run as JSON (docs/report-schema.md, "The trade JSON") and as a table for a terminal.
#include <cmath>
#include <cstdio>
#include <ostream>

#include <nlohmann/json.hpp>

#include "bench/trade_json.h"

namespace shadecheck::trade {
namespace {

// JSON has no NaN or infinity: written as strings, as in the validation report.
nlohmann::json number(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    return x;
}

nlohmann::json variantJson(const TradeVariant& v) {
    nlohmann::json j = {{"name", v.name},
                        {"error", number(v.error)},
                        {"timeNs", number(v.timeNs)},
                        {"timeSpread", number(v.timeSpread)},
                        {"onFront", v.onFront},
                        {"dominatedBy", v.onFront ? nlohmann::json(nullptr) : nlohmann::json(v.dominatedBy)},
                        {"worstCase", v.worstCase},
                        {"check", v.check}};
    if (v.errorUlps) j["errorUlps"] = number(*v.errorUlps);
    if (v.rmsError) j["rmsError"] = number(*v.rmsError);
    if (v.maxError) j["maxError"] = number(*v.maxError);
    return j;
}

std::string format(const char* spec, double x) {
    char text[64];
    std::snprintf(text, sizeof text, spec, x);
    return text;
}

}  // namespace

std::string toJsonText(const TradeRun& run) {
    nlohmann::json axes = nlohmann::json::array();
    for (const TradeAxis& a : run.axes) {
        nlohmann::json variants = nlohmann::json::array(), front = nlohmann::json::array();
        for (const TradeVariant& v : a.variants) {
            variants.push_back(variantJson(v));
            if (v.onFront) front.push_back(v.name);
        }
        axes.push_back({{"name", a.name},
                        {"description", a.description},
                        {"reference", a.reference},
                        {"errorMetric", a.errorMetric},
                        {"timeUnit", a.timeUnit},
                        {"front", front},
                        {"variants", variants}});
    }
    nlohmann::json j = {{"schema", kTradeSchema},
                        {"schemaVersion", kTradeSchemaVersion},
                        {"tool", "shadecheck_trade"},
                        {"size", run.size},
                        {"createdAt", run.createdAt},
                        {"wallSeconds", number(run.wallSeconds)},
                        {"denormals", run.denormals},
                        {"threads", run.threads},
                        {"build", {{"compiler", run.compiler}, {"flags", run.flags}, {"commit", run.commit}}},
                        {"machine", {{"cpu", run.cpu}, {"hardwareThreads", run.hardwareThreads}}},
                        {"axes", axes}};
    return j.dump(2) + "\n";
}

void printTable(const TradeRun& run, std::ostream& out) {
    for (const TradeAxis& a : run.axes) {
        out << "\n## " << a.name << ": " << a.description << "\n"
            << "error: " << a.errorMetric << ", against " << a.reference << "; time: " << a.timeUnit << "\n\n"
            << "| variant | error | ULPs | RMS error | max error | time | spread | Pareto |\n"
            << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n";
        for (const TradeVariant& v : a.variants) {
            out << "| " << v.name << " | " << format("%.3g", v.error) << " | "
                << (v.errorUlps ? format("%.3g", *v.errorUlps) : "") << " | "
                << (v.rmsError ? format("%.3g", *v.rmsError) : "") << " | "
                << (v.maxError ? format("%.3g", *v.maxError) : "") << " | " << format("%.4g", v.timeNs) << " | "
                << format("%.0f%%", 100.0 * v.timeSpread) << " | "
                << (v.onFront ? std::string("front") : "dominated by " + v.dominatedBy) << " |\n";
        }
    }
    out << "\n" << run.axes.size() << " axes, " << run.size << " size, " << run.threads << " threads, denormals "
        << run.denormals << ", " << format("%.1f", run.wallSeconds) << " s\n";
}

}  // namespace shadecheck::trade
