// Reads POV-Ray 3.7's statistics output (what `+GA` prints to stderr at the end of a render): the
// parse, bounding and trace times, wall and CPU, as POV-Ray measured them itself.
#pragma once

#include <optional>
#include <string>

namespace shadecheck::bench {

struct PovrayPhaseTime {
    double wallSeconds = 0.0;  // "(0.909 seconds)"
    double cpuSeconds = 0.0;   // "with 0.810 CPU-seconds total"
    int threads = 0;           // "using 1 thread(s)"
};

struct PovrayStatistics {
    std::optional<PovrayPhaseTime> parse, bounding, trace;
};

// Each phase is read from a line "  <Phase> Time:  0 hours  0 minutes  0 seconds (W seconds)"
// followed by "  using T thread(s) with C CPU-seconds total". A phase that is absent stays empty.
PovrayStatistics parsePovrayStatistics(const std::string& output);

}  // namespace shadecheck::bench
