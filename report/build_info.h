// What a report records about where it was made: the machine, the compiler and flags, the commit.
#pragma once

#include <string>

namespace shadecheck {

struct BuildInfo {
    std::string version;    // shadecheck's own version
    std::string compiler;   // "GCC 12.2.0"
    std::string flags;      // compile flags of the build type
    std::string buildType;  // Release, RelWithDebInfo, ...
    std::string commit;     // git commit at configure time, or "unknown"
};

struct MachineInfo {
    std::string cpu;  // the processor's brand string
    unsigned hardwareThreads = 0;
    std::string os;         // uname: sysname release machine
    std::string isa;        // the instruction set the SIMD paths were held to (SHADECHECK_ISA): "avx2"
    std::string nativeIsa;  // the widest one this CPU allows: "avx512"
};

BuildInfo buildInfo();
// Throws IsaError when SHADECHECK_ISA is unknown or names an ISA this CPU lacks.
MachineInfo machineInfo();

}  // namespace shadecheck
