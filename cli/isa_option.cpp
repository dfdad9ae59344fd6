#include "cli/isa_option.h"

#include "models/isa.h"

namespace shadecheck::cli {

void addIsaOption(CLI::App& command, std::string& isa) {
    command.add_option("--isa", isa,
                       "Instruction set for Embree's kernels and the batch evaluation: sse2, sse4.2, avx, avx2, avx512 "
                       "or native (default: $SHADECHECK_ISA, else native)");
}

void applyIsaOption(const std::string& isa) {
    const Isa chosen = isa.empty() ? selectedIsa() : resolveIsa(isa, "--isa");
    if (!isa.empty()) setSelectedIsa(chosen);
}

}  // namespace shadecheck::cli
