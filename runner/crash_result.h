// The verdict for a case whose plugin process died (crashed, hung, exited early): a failure of
// the model, with the call it was in, the arguments and the tail of its stderr.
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
};

ValidationResult crashResult(const CrashedCase& c, const ChildOutcome& out);

}  // namespace shadecheck::runner
