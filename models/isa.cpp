#include "models/isa.h"

#include <cpuid.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

namespace shadecheck {

std::string_view isaName(Isa isa) {
    switch (isa) {
        case Isa::Sse2: return "sse2";
        case Isa::Sse42: return "sse4.2";
        case Isa::Avx: return "avx";
        case Isa::Avx2: return "avx2";
        case Isa::Avx512: return "avx512";
    }
    return "?";
}

std::optional<Isa> parseIsa(std::string_view name) {
    for (Isa isa : kAllIsas)
        if (isaName(isa) == name) return isa;
    return std::nullopt;
}

namespace {

// Whether the CPU has every feature of x86-64 level 2, 3 or 4 (what the kernels are compiled
// for). GCC tests a level by name; clang 14 (the fuzz build) knows single features only, so there
// the level's defining ones are tested (v3's F16C, LZCNT and MOVBE came with AVX2 on every CPU).
bool hasLevel(int level) {
#if defined(__clang__)
    const bool v2 = __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt");
    const bool v3 = v2 && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                    __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
    const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                    __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                    __builtin_cpu_supports("avx512vl");
#else
    const bool v2 = __builtin_cpu_supports("x86-64-v2");
    const bool v3 = __builtin_cpu_supports("x86-64-v3");
    const bool v4 = __builtin_cpu_supports("x86-64-v4");
#endif
    return level == 2 ? v2 : level == 3 ? v3 : v4;
}

}  // namespace

bool cpuSupports(Isa isa) {
    // The runtime's checks include the OS's XSAVE state (XCR0) for the AVX and AVX-512 registers.
    switch (isa) {
        case Isa::Sse2: return true;  // part of x86-64
        case Isa::Sse42: return hasLevel(2);
        case Isa::Avx: return hasLevel(2) && __builtin_cpu_supports("avx");
        case Isa::Avx2: return hasLevel(3);
        case Isa::Avx512: return hasLevel(4);
    }
    return false;
}

Isa nativeIsa() {
    Isa best = Isa::Sse2;
    for (Isa isa : kAllIsas)
        if (cpuSupports(isa)) best = isa;
    return best;
}

namespace {

// The "model name" line of /proc/cpuinfo: what the operating system (lscpu, Google Benchmark,
// scripts/bench-compare's baseline key) calls the CPU. Empty when there is none.
std::string osCpuModel() {
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);) {
        if (line.rfind("model name", 0) != 0) continue;
        const auto colon = line.find(':');
        const auto first = colon == std::string::npos ? colon : line.find_first_not_of(" \t", colon + 1);
        return first == std::string::npos ? std::string() : line.substr(first);
    }
    return {};
}

// The processor's brand string from CPUID leaves 0x80000002-4 (a hypervisor may set it apart from
// the operating system's name). Empty when the CPU has none.
std::string cpuidBrand() {
    unsigned regs[12]{};
    unsigned maxLeaf = __get_cpuid_max(0x80000000u, nullptr);
    if (maxLeaf < 0x80000004u) return {};
    for (unsigned k = 0; k < 3; ++k)
        __get_cpuid(0x80000002u + k, &regs[4 * k], &regs[4 * k + 1], &regs[4 * k + 2], &regs[4 * k + 3]);
    char brand[sizeof regs + 1]{};
    std::memcpy(brand, regs, sizeof regs);
    std::string model(brand);
    const auto first = model.find_first_not_of(' ');
    const auto last = model.find_last_not_of(' ');
    return first == std::string::npos ? std::string() : model.substr(first, last - first + 1);
}

}  // namespace

std::string cpuModel() {
    if (std::string model = osCpuModel(); !model.empty()) return model;
    if (std::string brand = cpuidBrand(); !brand.empty()) return brand;
    return "unknown CPU";
}

Isa resolveIsa(std::string_view request, std::string_view source) {
    if (request.empty() || request == "native") return nativeIsa();
    const std::optional<Isa> isa = parseIsa(request);
    if (!isa)
        throw IsaError(std::string(source) + " = '" + std::string(request) +
                       "': not an instruction set (sse2, sse4.2, avx, avx2, avx512 or native)");
    if (!cpuSupports(*isa))
        throw IsaError(std::string(source) + " = '" + std::string(request) + "': this CPU (" + cpuModel() +
                       ") lacks it; it allows up to " + std::string(isaName(nativeIsa())));
    return *isa;
}

Isa selectedIsa() {
    const char* value = std::getenv(kIsaVariable);
    return resolveIsa(value ? value : "", kIsaVariable);
}

void setSelectedIsa(Isa isa) { ::setenv(kIsaVariable, std::string(isaName(isa)).c_str(), 1); }

std::string embreeDeviceConfig(Isa isa) { return "isa=" + std::string(isaName(isa)); }

}  // namespace shadecheck
