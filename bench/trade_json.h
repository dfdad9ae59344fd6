// The trade run as a JSON document (docs/report-schema.md, "The trade JSON"; read back by
// report/trade_document.h) and as a readable table.
#pragma once

#include <iosfwd>
#include <string>

#include "bench/trade.h"

namespace shadecheck::trade {

inline constexpr const char* kTradeSchema = "shadecheck-trade";
inline constexpr int kTradeSchemaVersion = 1;

std::string toJsonText(const TradeRun& run);
void printTable(const TradeRun& run, std::ostream& out);

}  // namespace shadecheck::trade
