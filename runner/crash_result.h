// The verdict for a case whose plugin or shader process died (crashed, hung, exited early): a
// failure of the model, with the call it was in (a plugin's), the arguments and the tail of its
// stderr.
#pragma once

#include <string>

#include "plugin/isolated_process.h"
#include "validators/config.h"
#include "validators/result.h"

namespace shadecheck::runner {

struct CrashedCase {
    std::string validator, model, preset;
    Tier tier = Tier::Quick;
    std::string reproduce;
    std::string precision = "float64";  // judged at
    std::string candidate = "plugin";   // what ran in the process: "plugin" or "shader"
};

ValidationResult crashResult(const CrashedCase& c, const ChildOutcome& out);

}  // namespace shadecheck::runner
