#include "bench/povray_statistics.h"

#include <regex>

namespace shadecheck::bench {
namespace {

std::optional<PovrayPhaseTime> phase(const std::string& output, const std::string& name) {
    // The progress lines end in '\r', so [\s]* also spans a carriage return before the newline.
    const std::regex pattern(name +
                             R"( Time:\s+\d+ hours\s+\d+ minutes\s+\d+ seconds \(([0-9.]+) seconds\)\s+)"
                             R"(using (\d+) thread\(s\) with ([0-9.]+) CPU-seconds total)");
    std::smatch m;
    if (!std::regex_search(output, m, pattern)) return std::nullopt;
    return PovrayPhaseTime{std::stod(m[1].str()), std::stod(m[3].str()), std::stoi(m[2].str())};
}

}  // namespace

PovrayStatistics parsePovrayStatistics(const std::string& output) {
    return {phase(output, "Parse"), phase(output, "Bounding"), phase(output, "Trace")};
}

}  // namespace shadecheck::bench
