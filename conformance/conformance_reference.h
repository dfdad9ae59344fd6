// What shadecheck_add_conformance(... REFERENCE <model> MAP <expr> REFERENCE_VALUES <file>
// DIFF_TOLERANCE <x> DIFF_EVAL_ONLY) declared for a target's C++ models: the differential check
// each of them gets (validators/differential.h). The CMake function generates the definition of
// conformanceReference() for every target; with none of these options it is empty.
#pragma once

#include <string>

namespace shadecheck {

struct ConformanceReference {
    std::string model;            // a built-in model name; empty: no comparison with a model
    std::string map;              // the parameter map, "alpha=roughness^2"; empty: by name
    std::string referenceValues;  // a reference-values file (docs/reference-values.md); empty: none
    double tolerance = 0.0;       // 0: the default, differentialTolerance(the model's precision)
    bool evalOnly = false;        // compare eval only, not pdf and the sample distribution
};

ConformanceReference conformanceReference();

}  // namespace shadecheck
