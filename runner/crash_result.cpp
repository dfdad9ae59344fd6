#include "runner/crash_result.h"

namespace shadecheck::runner {

ValidationResult crashResult(const CrashedCase& c, const ChildOutcome& out) {
    ValidationResult r;
    r.validator = c.validator;
    r.model = c.model;
    r.preset = c.preset;
    r.verdict = Verdict::Fail;
    r.claimed = true;  // every model claims to run to completion
    r.holds = false;
    r.figureName = "plugin process";
    r.figure = out.kind == ChildOutcome::Kind::Signaled ? out.signal : -1;
    r.thresholdText = "runs to completion";
    r.worst.what = describeCall(out.lastCall);
    const std::string function = out.lastCall.function;
    const double* a = out.lastCall.arguments;
    if (function == "eval" || function == "pdf") {
        r.worst.wi = {a[0], a[1], a[2]};
        r.worst.wo = {a[3], a[4], a[5]};
    } else if (function == "sample") {
        r.worst.wo = {a[0], a[1], a[2]};
    }
    r.tier = toString(c.tier);
    r.precision = c.precision;
    r.message = "the plugin's process " + out.describe();
    const std::string stderrTail = out.errorTail(3);
    if (!stderrTail.empty()) r.notes.push_back("plugin stderr: " + stderrTail);
    r.reproduce = c.reproduce;
    return r;
}

}  // namespace shadecheck::runner
