#include "bench/power_law_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace shadecheck::bench {
namespace {

// Exact power laws are recovered to rounding: the logs carry ~1e-16 relative error each, and the
// least-squares slope over sizes spanning 10^3 amplifies it by at most ~1/log(10^3) per point,
// so 1e-12 leaves a wide margin.
constexpr double kExact = 1e-12;

TEST(PowerLawFit, RecoversAnExactPowerLaw) {
    for (double exponent : {1.0, 0.5, 2.0, 0.1}) {
        std::vector<double> sizes{1e3, 1e4, 1e5, 1e6}, costs;
        for (double n : sizes) costs.push_back(3e-9 * std::pow(n, exponent));
        const PowerLawFit fit = fitPowerLaw(sizes, costs);
        EXPECT_NEAR(fit.exponent, exponent, kExact);
        EXPECT_NEAR(fit.coefficient / 3e-9, 1.0, 1e-9);
        EXPECT_NEAR(fit.rSquared, 1.0, kExact);
        // SSE = Syy − b·Sxy cancels to ~1e-15 absolute; its square root over sqrt(2·Sxx) is ~1e-8.
        EXPECT_NEAR(fit.exponentStandardError, 0.0, 1e-6);
    }
}

TEST(PowerLawFit, LogarithmicGrowthHasASmallExponent) {
    // cost = log2(n): between 10^3 and 10^6 the slope of log cost against log n is
    // d ln(ln n)/d ln n = 1/ln n, between 1/ln(10^6) = 0.072 and 1/ln(10^3) = 0.145.
    std::vector<double> sizes{1e3, 1e4, 1e5, 1e6}, costs;
    for (double n : sizes) costs.push_back(std::log2(n));
    const PowerLawFit fit = fitPowerLaw(sizes, costs);
    EXPECT_GT(fit.exponent, 0.072);
    EXPECT_LT(fit.exponent, 0.145);
    EXPECT_GT(fit.exponentStandardError, 0.0);  // not a straight line in log-log space
}

TEST(PowerLawFit, StandardErrorMatchesTheTextbookFormula) {
    // Two points on the line and one off it by a factor e: residuals are known in closed form.
    // x = ln 1, ln e, ln e² = 0, 1, 2; y = 0, 2, 2 → slope 1, residuals (-1/3, 2/3, -1/3),
    // SSE 2/3, Sxx 2: SE = sqrt(SSE/(n-2)/Sxx) = sqrt(1/3).
    const double e = std::exp(1.0);
    const PowerLawFit fit = fitPowerLaw({1.0, e, e * e}, {1.0, e * e, e * e});
    EXPECT_NEAR(fit.exponent, 1.0, kExact);
    EXPECT_NEAR(fit.exponentStandardError, std::sqrt(1.0 / 3.0), kExact);
}

TEST(PowerLawFit, RejectsInputItCannotFit) {
    EXPECT_THROW(fitPowerLaw({1.0}, {1.0}), std::invalid_argument);
    EXPECT_THROW(fitPowerLaw({1.0, 2.0}, {1.0}), std::invalid_argument);
    EXPECT_THROW(fitPowerLaw({2.0, 2.0}, {1.0, 3.0}), std::invalid_argument);
    EXPECT_THROW(fitPowerLaw({1.0, 2.0}, {1.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(fitPowerLaw({-1.0, 2.0}, {1.0, 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace shadecheck::bench
