// Command-line arguments of the plain timed tools (shadecheck_bench_render, _scaling): a usage
// error that names the option and the value, for exit code 2.
#pragma once

#include <stdexcept>
#include <string>

#include "models/isa.h"

namespace shadecheck::bench {

class UsageError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// `text` as an integer in [lo, hi], or a UsageError naming `option` and `text`.
inline int integerArgument(const std::string& option, const std::string& text, int lo, int hi) {
    std::size_t used = 0;
    int value = 0;
    try {
        value = std::stoi(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || value < lo || value > hi)
        throw UsageError(option + ": '" + text + "' is not an integer in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "]");
    return value;
}

// --isa NAME: holds this tool and its children to that instruction set (sets SHADECHECK_ISA), or
// a UsageError naming the option, the value and why (unknown name, or one this CPU lacks).
inline void applyIsaArgument(const std::string& text) {
    try {
        setSelectedIsa(resolveIsa(text, "--isa"));
    } catch (const IsaError& e) {
        throw UsageError(e.what());
    }
}

// The instruction set this run is held to, and the CPU, for a benchmark's JSON: SHADECHECK_ISA
// (set by --isa) resolved, or a UsageError when the variable names an unknown or missing ISA.
inline std::string runIsa() {
    try {
        return std::string(isaName(selectedIsa()));
    } catch (const IsaError& e) {
        throw UsageError(e.what());
    }
}

}  // namespace shadecheck::bench
