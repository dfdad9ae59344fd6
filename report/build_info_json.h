// The `build` and `machine` objects every shadecheck JSON (report, bench) writes, in one form.
#pragma once

#include <nlohmann/json.hpp>

#include "report/build_info.h"

namespace shadecheck {

inline nlohmann::json buildJson(const BuildInfo& b) {
    return {{"version", b.version}, {"compiler", b.compiler}, {"flags", b.flags}, {"buildType", b.buildType},
            {"commit", b.commit}};
}

inline nlohmann::json machineJson(const MachineInfo& m) {
    return {{"cpu", m.cpu},
            {"hardwareThreads", m.hardwareThreads},
            {"os", m.os},
            {"isa", m.isa},
            {"nativeIsa", m.nativeIsa}};
}

}  // namespace shadecheck
