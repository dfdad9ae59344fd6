#include "report/build_info.h"

#include <sys/utsname.h>

#include <thread>

#include "models/isa.h"
#include "report/build_info_config.h"

namespace shadecheck {

BuildInfo buildInfo() {
    BuildInfo info;
    info.version = SHADECHECK_VERSION;
#if defined(__clang__)
    info.compiler = "Clang " __clang_version__;
#elif defined(__GNUC__)
    info.compiler = "GCC " __VERSION__;
#else
    info.compiler = "unknown";
#endif
    info.flags = SHADECHECK_CXX_FLAGS;
    info.buildType = SHADECHECK_BUILD_TYPE;
    info.commit = SHADECHECK_COMMIT;
    return info;
}

MachineInfo machineInfo() {
    MachineInfo info;
    info.cpu = cpuModel();
    info.hardwareThreads = std::thread::hardware_concurrency();
    struct utsname name {};
    if (::uname(&name) == 0) info.os = std::string(name.sysname) + " " + name.release + " " + name.machine;
    info.isa = isaName(selectedIsa());
    info.nativeIsa = isaName(nativeIsa());
    return info;
}

}  // namespace shadecheck
