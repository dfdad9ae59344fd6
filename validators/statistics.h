// The statistics the validators rest on: chi-square goodness of fit with pooling of low-count
// cells, the regularized incomplete gamma function for its p-value, the Šidák correction over
// several tests, and normal and binomial confidence bounds.
#pragma once

#include <cstdint>
#include <vector>

namespace shadecheck {

// Pooling threshold for expected cell counts of a chi-square test (Cochran's rule; pbrt-v4
// CHI2_MINFREQ).
inline constexpr double kMinExpectedCount = 5.0;

// P(a, x) and Q(a, x) = 1 − P(a, x), the regularized lower and upper incomplete gamma functions
// (Numerical Recipes 3rd ed. §6.2: series for x < a + 1, Lentz continued fraction otherwise).
double regularizedGammaP(double a, double x);
double regularizedGammaQ(double a, double x);

// P(X² ≥ statistic) for a chi-square variable with `dof` degrees of freedom: Q(dof/2, statistic/2).
double chiSquareSurvival(double statistic, double dof);

// The per-test level that keeps the family-wise level at `alpha` over `tests` independent tests
// (Šidák 1967): 1 − (1 − alpha)^(1/tests).
double sidakLevel(double alpha, int tests);

// Standard normal upper tail P(Z > z) and its inverse (the z with P(Z > z) = p).
double normalUpperTail(double z);
double normalUpperQuantile(double p);

// Pearson's chi-square of observed counts against expected counts (same length). Cells whose
// expected count is below `minExpected` are pooled into one cell (Cochran's rule, as pbrt-v4 and
// Mitsuba do). A cell expected to be empty (expected 0 with no variance) that holds more than
// `zeroCellTolerance` of all samples rejects outright: no statistic can excuse samples where the
// pdf is zero. An expected count that is 0 only within its variance (the rounding of a pdf that
// integrates to 1 + u, leaving nothing for the draws it declines) is an estimate like any other.
struct ChiSquareResult {
    double statistic = 0.0;
    int dof = 0;
    double pValue = 1.0;
    int cellsUsed = 0;    // after pooling, including the pooled cell
    int cellsPooled = 0;  // cells merged into the pooled cell
    bool zeroCellReject = false;
};

//
// `expectedVariance` (optional, same length) is the variance of each expected count when it is
// itself an estimate (quadrature): the cell's term becomes (O − E)²/(E + var), the Pearson term
// with the estimate's variance added to the multinomial one.
ChiSquareResult chiSquareTest(const std::vector<double>& observed, const std::vector<double>& expected,
                              double minExpected = 5.0, double zeroCellTolerance = 1e-5,
                              const std::vector<double>& expectedVariance = {});

// Mean of n samples with a two-sided normal confidence interval at level alpha:
// mean ± z_{alpha/2}·s/√n, s the sample standard deviation.
struct MeanBound {
    double mean = 0.0;
    double standardError = 0.0;
    double lower = 0.0;
    double upper = 0.0;
};

MeanBound normalBound(double sum, double sumSquares, std::uint64_t n, double alpha);

// Binomial(n, p): P(X ≤ k), and the smallest k with P(X > k) ≤ alpha (and the largest k with
// P(X < k) ≤ alpha): the counts a correct test at level p may reach by chance.
double binomialCdf(int k, int n, double p);
int binomialUpperCount(int n, double p, double alpha);
int binomialLowerCount(int n, double p, double alpha);

}  // namespace shadecheck
