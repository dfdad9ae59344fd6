// --isa on the commands that render or benchmark: the instruction set for the whole run, passed
// to every child (the scene tool, the benchmark executables) as SHADECHECK_ISA.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace shadecheck::cli {

void addIsaOption(CLI::App& command, std::string& isa);

// Checks the --isa value (or, when it is empty, SHADECHECK_ISA) against this CPU and sets
// SHADECHECK_ISA to it for this process and its children. Throws IsaError (bad input: exit 2)
// naming the option or variable and the value.
void applyIsaOption(const std::string& isa);

}  // namespace shadecheck::cli
