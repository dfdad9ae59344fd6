// Fits cost = a·size^b by least squares on (log size, log cost): the exponent b says how a cost
// grows with the work (1 linear, 0.5 square root, near 0 logarithmic-like).
#pragma once

#include <vector>

namespace shadecheck::bench {

struct PowerLawFit {
    double exponent = 0.0;     // b
    double coefficient = 0.0;  // a
    double rSquared = 0.0;     // of the straight line in log-log space
    // Standard error of b from the residuals (n − 2 degrees of freedom); 0 for two points.
    double exponentStandardError = 0.0;
};

// Needs at least two points with distinct sizes, every size and cost > 0; throws
// std::invalid_argument otherwise.
PowerLawFit fitPowerLaw(const std::vector<double>& sizes, const std::vector<double>& costs);

}  // namespace shadecheck::bench
