// `shadecheck list`: every built-in model with its claims, parameters and presets, each preset
// evaluated at fixed directions and its albedo estimated with the model's own sampler.
#pragma once

#include <iosfwd>
#include <string>

namespace shadecheck::runner {

struct ListOptions {
    std::string model;     // empty: all models
    bool evaluate = true;  // evaluate each preset
};

int runList(const ListOptions& options, std::ostream& out);

}  // namespace shadecheck::runner
