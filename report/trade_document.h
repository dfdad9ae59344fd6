// Reading a speed/accuracy trade document (bench/trade_json.h writes it; docs/report-schema.md,
// "The trade JSON") for the HTML report's speed/accuracy plot.
#pragma once

#include <filesystem>
#include <string>

namespace shadecheck {

inline constexpr const char* kTradeSchemaName = "shadecheck-trade";
inline constexpr int kTradeSchemaVersionRead = 1;
inline constexpr const char* kBenchSchemaName = "shadecheck-bench";

// Checks that `text` is a trade document (or a bench document holding one under "trade") of the version read here (every axis named, every
// variant with a name, an error and a time) and returns it as compact JSON. Throws
// std::invalid_argument naming `sourceName` and the JSON path of the problem.
std::string checkTradeDocument(const std::string& text, const std::string& sourceName);

// The same for a file; the message names the file when it cannot be read.
std::string readTradeDocument(const std::filesystem::path& file);

}  // namespace shadecheck
