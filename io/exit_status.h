// How every shadecheck executable ends after an error: one mapping from the error to the exit
// code (2 bad input or usage, 3 internal error) and to the message, instead of a ladder of catch
// blocks in each main.
#pragma once

#include <optional>
#include <ostream>
#include <string_view>

namespace shadecheck {

// The mark of an error the user can fix (a malformed file, an out-of-range value, a refused
// output): the error types that mean bad input derive from it beside their std:: base. The
// std::invalid_argument family (usage, parameter and ISA errors) counts as bad input too.
class BadInput {
public:
    virtual ~BadInput() = default;
};

// In a catch block: prints the error being handled as "TOOL: message" ("TOOL: internal error:
// message" when it is not bad input, nor an output the system could not write; no "TOOL: " when
// `tool` is empty) and returns the exit code for it: 2 for bad input, 3 otherwise.
int reportFailure(std::string_view tool, std::ostream& err);

// Runs one step of a job: nullopt when it returned, else the exit code reportFailure gives for
// what it threw (after printing the message).
template <typename Step>
std::optional<int> exitCodeIfItThrows(std::string_view tool, std::ostream& err, Step&& step) {
    try {
        step();
        return std::nullopt;
    } catch (...) {
        return reportFailure(tool, err);
    }
}

}  // namespace shadecheck
