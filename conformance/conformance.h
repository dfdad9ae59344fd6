// A user's conformance test: the models a user's own project puts through the whole validator
// suite, as GoogleTest cases (one per model × preset). Used through the CMake function
// shadecheck_add_conformance (cmake/shadecheckConformance.cmake).
#pragma once

#include <vector>

#include "models/registry.h"

namespace shadecheck {

// Defined by the user's conformance source, e.g.
//   std::vector<ModelEntry> shadecheck::conformanceModels() { return {makeEntry<MyBrdf>()}; }
// A model that ships in float is judged at float32 with makeEntry<MyBrdf, float>().
std::vector<ModelEntry> conformanceModels();

}  // namespace shadecheck
