#include "bench/power_law_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shadecheck::bench {

PowerLawFit fitPowerLaw(const std::vector<double>& sizes, const std::vector<double>& costs) {
    if (sizes.size() != costs.size())
        throw std::invalid_argument("fitPowerLaw: " + std::to_string(sizes.size()) + " sizes but " +
                                    std::to_string(costs.size()) + " costs");
    const std::size_t n = sizes.size();
    if (n < 2) throw std::invalid_argument("fitPowerLaw: needs at least two points, got " + std::to_string(n));
    std::vector<double> x(n), y(n);
    for (std::size_t k = 0; k < n; ++k) {
        if (!(sizes[k] > 0.0) || !(costs[k] > 0.0))
            throw std::invalid_argument("fitPowerLaw: point " + std::to_string(k) + " has size " +
                                        std::to_string(sizes[k]) + " and cost " + std::to_string(costs[k]) +
                                        " (both must be > 0)");
        x[k] = std::log(sizes[k]);
        y[k] = std::log(costs[k]);
    }
    double meanX = 0.0, meanY = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        meanX += x[k];
        meanY += y[k];
    }
    meanX /= double(n);
    meanY /= double(n);
    // Centred sums: the ordinary least-squares line y = log a + b x.
    double sxx = 0.0, sxy = 0.0, syy = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
        sxx += (x[k] - meanX) * (x[k] - meanX);
        sxy += (x[k] - meanX) * (y[k] - meanY);
        syy += (y[k] - meanY) * (y[k] - meanY);
    }
    if (!(sxx > 0.0)) throw std::invalid_argument("fitPowerLaw: every size is the same");
    PowerLawFit fit;
    fit.exponent = sxy / sxx;
    fit.coefficient = std::exp(meanY - fit.exponent * meanX);
    const double residual = std::max(0.0, syy - fit.exponent * sxy);
    fit.rSquared = syy > 0.0 ? 1.0 - residual / syy : 1.0;
    if (n > 2) fit.exponentStandardError = std::sqrt(residual / double(n - 2) / sxx);
    return fit;
}

}  // namespace shadecheck::bench
