#include "report/trade_document.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/json_duplicate_keys.h"
#include "io/read_file.h"

namespace shadecheck {

std::string checkTradeDocument(const std::string& text, const std::string& sourceName) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw std::invalid_argument(sourceName + ": not JSON: " + e.what());
    }
    if (const auto duplicate = firstDuplicateKey(text))
        throw std::invalid_argument(sourceName + ": " + *duplicate + kDuplicateKeyProblem);
    // `shadecheck bench --trade --json` writes a bench document with the trade under /trade.
    std::string prefix;
    if (j.is_object() && j.contains("schema") && j["schema"] == kBenchSchemaName) {
        if (!j.contains("trade") || !j["trade"].is_object())
            throw std::invalid_argument(sourceName + ": /trade: this bench document holds no trade run (run `shadecheck bench --trade`)");
        nlohmann::json trade = j["trade"];
        j = std::move(trade);
        prefix = "/trade";
    }
    auto fail = [&](const std::string& path, const std::string& problem) {
        throw std::invalid_argument(sourceName + ": " + prefix + path + ": " + problem);
    };
    if (!j.is_object() || !j.contains("schema") || j["schema"] != kTradeSchemaName)
        fail("/schema", std::string("expected \"") + kTradeSchemaName + "\" or \"" + kBenchSchemaName + "\", found " +
                            (j.is_object() && j.contains("schema") ? j["schema"].dump() : std::string("nothing")));
    if (!j.contains("schemaVersion") || j["schemaVersion"] != kTradeSchemaVersionRead)
        fail("/schemaVersion", "expected " + std::to_string(kTradeSchemaVersionRead) + ", found " +
                                   (j.contains("schemaVersion") ? j["schemaVersion"].dump() : std::string("nothing")));
    if (!j.contains("axes") || !j["axes"].is_array()) fail("/axes", "expected an array");
    for (std::size_t k = 0; k < j["axes"].size(); ++k) {
        const nlohmann::json& a = j["axes"][k];
        const std::string where = "/axes/" + std::to_string(k);
        if (!a.is_object() || !a.contains("name") || !a["name"].is_string()) fail(where + "/name", "expected a string");
        if (!a.contains("variants") || !a["variants"].is_array()) fail(where + "/variants", "expected an array");
        for (std::size_t i = 0; i < a["variants"].size(); ++i) {
            const nlohmann::json& v = a["variants"][i];
            const std::string at = where + "/variants/" + std::to_string(i);
            if (!v.is_object() || !v.contains("name") || !v["name"].is_string()) fail(at + "/name", "expected a string");
            // A number, or "nan"/"inf" (JSON has no such numbers).
            for (const char* field : {"error", "timeNs"})
                if (!v.contains(field) || !(v[field].is_number() || v[field].is_string()))
                    fail(at + "/" + field, "expected a number, found " + (v.contains(field) ? v[field].dump() : std::string("nothing")));
            if (!v.contains("onFront") || !v["onFront"].is_boolean()) fail(at + "/onFront", "expected true or false");
        }
    }
    return j.dump();
}

std::string readTradeDocument(const std::filesystem::path& file) {
    std::string text;
    try {
        text = readFileWhole(file, 256ull << 20);  // a trade run of every axis is a few MiB
    } catch (const InputFileError& e) {
        throw std::invalid_argument(e.what());
    }
    return checkTradeDocument(text, file.string());
}

}  // namespace shadecheck
