#include "report/trade_document.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/json_reader.h"
#include "io/read_file.h"

namespace shadecheck {

namespace {

using nlohmann::json;

// A trade run: its schema and version, and axes of named variants with an error and a time each
// (a number, or "nan"/"inf": JSON has no such numbers) and whether it is on the Pareto front.
void checkTrade(const JsonNode& trade) {
    const JsonNode schema = trade.at("schema");
    if (schema.value() != kTradeSchemaName)
        schema.fail(std::string("expected \"") + kTradeSchemaName + "\" or \"" + kBenchSchemaName + "\", got " +
                    JsonNode::shortDump(schema.value()));
    const JsonNode version = trade.at("schemaVersion");
    if (version.value() != kTradeSchemaVersionRead)
        version.fail("expected " + std::to_string(kTradeSchemaVersionRead) + ", got " +
                     JsonNode::shortDump(version.value()));
    const JsonNode axes = trade.at("axes");
    for (std::size_t k = 0; k < axes.arraySize(); ++k) {
        const JsonNode axis = axes.at(k);
        axis.at("name").string();
        const JsonNode variants = axis.at("variants");
        for (std::size_t i = 0; i < variants.arraySize(); ++i) {
            const JsonNode variant = variants.at(i);
            variant.at("name").string();
            variant.at("error").numberOrNonFinite();
            variant.at("timeNs").numberOrNonFinite();
            variant.at("onFront").boolean();
        }
    }
}

}  // namespace

std::string checkTradeDocument(const std::string& text, const std::string& sourceName) {
    try {
        const json document = parseJsonDocument(text, sourceName);
        const JsonNode root(document, sourceName);
        // `shadecheck bench --trade --json` writes a bench document with the trade under /trade.
        if (root.has("schema") && root.at("schema").value() == kBenchSchemaName) {
            if (!root.has("trade"))
                root.fail(
                    "missing required key 'trade': this bench document holds no trade run (run `shadecheck bench "
                    "--trade`)");
            checkTrade(root.at("trade"));
            return root.at("trade").value().dump();
        }
        checkTrade(root);
        return document.dump();
    } catch (const JsonInputError& e) {
        throw std::invalid_argument(e.what());
    }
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
