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
    r.figureName = c.candidate + " process";
    r.figure = out.kind == ChildOutcome::Kind::Signaled ? out.signal : -1;
    r.thresholdText = "runs to completion";
    // A plugin's worker records the call it is in; a shader's only whether the driver was making
    // its pipeline (it evaluates on the device, which records nothing).
    const bool plugin = c.candidate == "plugin";
    const bool inPipeline = !plugin && out.lastCall.function == kPipelineStep;
    const std::string where = inPipeline ? " while the driver was making the compute pipeline" : "";
    r.worst.what = plugin ? describeCall(out.lastCall) : "in the shader's process" + where;
    const std::string function = out.lastCall.function;
    const double* a = out.lastCall.arguments;
    if (function == "eval" || function == "pdf") {
        r.worst.wi = {a[0], a[1], a[2]};
        r.worst.wo = {a[3], a[4], a[5]};
    } else if (function == "eval_batch" || function == "pdf_batch") {  // a[0] is the count
        r.worst.wi = {a[1], a[2], a[3]};
        r.worst.wo = {a[4], a[5], a[6]};
    } else if (function == "sample") {
        r.worst.wo = {a[0], a[1], a[2]};
    }
    r.tier = toString(c.tier);
    r.precision = c.precision;
    const ChildExit& exit = out;
    const bool hung = out.kind == ChildOutcome::Kind::TimedOut;
    r.message = "the " + c.candidate + "'s process " +
                (plugin ? out.describe()
                        : exit.describe() + where +
                              (hung ? " (a hang or an endless loop; --plugin-timeout sets the limit)" : ""));
    const std::string stderrTail = out.errorTail(3);
    if (!stderrTail.empty()) r.notes.push_back(c.candidate + " stderr: " + stderrTail);
    r.reproduce = c.reproduce;
    return r;
}

}  // namespace shadecheck::runner
