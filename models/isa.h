// The x86-64 instruction sets the SIMD paths (Embree's kernels, the batch evaluation) can be held
// to, and the one switch that chooses them for a whole run: SHADECHECK_ISA, or --isa on the
// commands that render or benchmark. Forcing a lower ISA than the CPU has is how the 8-wide and
// 4-wide paths are tested on an AVX-512 machine.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace shadecheck {

// Ordered: each includes every one before it. Avx2 means x86-64-v3 (AVX2, FMA, BMI2), Avx512
// x86-64-v4 (AVX-512 F, BW, CD, DQ, VL), Sse42 x86-64-v2 (SSE4.2, POPCNT).
enum class Isa { Sse2, Sse42, Avx, Avx2, Avx512 };

inline constexpr std::array kAllIsas{Isa::Sse2, Isa::Sse42, Isa::Avx, Isa::Avx2, Isa::Avx512};

// The instruction sets that per-ISA kernels (shadecheck_add_isa_kernels: the batch evaluation, the
// renderer's shape lists) are built for: 4, 4, 8 and 16 float lanes, half as many doubles.
inline constexpr std::array kKernelIsas{Isa::Sse2, Isa::Sse42, Isa::Avx2, Isa::Avx512};

// The kernels an ISA runs: its own, or for AVX (no FMA, no 8-wide integers) the SSE4.2 ones.
constexpr Isa kernelIsa(Isa isa) { return isa == Isa::Avx ? Isa::Sse42 : isa; }

// f(std::integral_constant<Isa, kernelIsa(isa)>{}): how a dispatcher reaches the kernels built for
// the ISA a run asked for, e.g. [](auto kernel) { return table<kernel.value>(); }.
template <typename F>
decltype(auto) withKernelIsa(Isa isa, F&& f) {
    switch (kernelIsa(isa)) {
        case Isa::Sse2:
            return f(std::integral_constant<Isa, Isa::Sse2>{});
        case Isa::Sse42:
            return f(std::integral_constant<Isa, Isa::Sse42>{});
        case Isa::Avx2:
            return f(std::integral_constant<Isa, Isa::Avx2>{});
        case Isa::Avx:
            break;  // kernelIsa never gives it
        case Isa::Avx512:
            break;
    }
    return f(std::integral_constant<Isa, Isa::Avx512>{});
}

inline constexpr const char* kIsaVariable = "SHADECHECK_ISA";

// "sse2", "sse4.2", "avx", "avx2", "avx512": the names SHADECHECK_ISA takes, and Embree's.
std::string_view isaName(Isa isa);

// The ISA of that name (not "native"); nullopt for any other text.
std::optional<Isa> parseIsa(std::string_view name);

// Whether this CPU, and the operating system's saving of its registers, allow the ISA.
bool cpuSupports(Isa isa);

// The widest ISA this CPU allows: what "native" means.
Isa nativeIsa();

// The CPU's name as the operating system gives it (/proc/cpuinfo's "model name", "AMD EPYC"), else
// the CPUID brand string, else "unknown CPU".
std::string cpuModel();

// Bad input: an unknown ISA name, or one this CPU lacks.
struct IsaError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// `request` ("native", "" or an ISA's name) as an ISA this CPU allows. Throws IsaError naming
// `source` (e.g. "SHADECHECK_ISA" or "--isa") and the value when the name is unknown or the CPU
// lacks that ISA.
Isa resolveIsa(std::string_view request, std::string_view source);

// SHADECHECK_ISA resolved (native when unset or empty); throws IsaError as resolveIsa does.
Isa selectedIsa();

// Sets SHADECHECK_ISA to `isa` for this process and the children it starts (the scene tool, the
// benchmark executables): how --isa reaches everything a command runs.
void setSelectedIsa(Isa isa);

// Embree's device configuration that holds its kernels to `isa` ("isa=avx2").
std::string embreeDeviceConfig(Isa isa);

}  // namespace shadecheck
