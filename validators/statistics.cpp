#include "validators/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace shadecheck {
namespace {

// Series P(a, x) = e^{-x} x^a / Γ(a+1) · Σ x^n / ((a+1)…(a+n)); converges for x < a + 1 in
// O(√a) terms, so the cap allows the large a of a 12,800-cell table.
double gammaSeries(double a, double x) {
    double term = 1.0 / a, sum = term, ap = a;
    for (int n = 0; n < 1000000; ++n) {
        ap += 1.0;
        term *= x / ap;
        sum += term;
        if (std::abs(term) < std::abs(sum) * 1e-16) break;
    }
    return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Continued fraction for Q(a, x) by the modified Lentz method; converges for x > a + 1.
double gammaContinuedFraction(double a, double x) {
    constexpr double tiny = 1e-300;
    double b = x + 1.0 - a, c = 1.0 / tiny, d = 1.0 / b, h = d;
    for (int i = 1; i < 1000000; ++i) {
        double an = -i * (i - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < tiny) d = tiny;
        c = b + an / c;
        if (std::abs(c) < tiny) c = tiny;
        d = 1.0 / d;
        double delta = d * c;
        h *= delta;
        if (std::abs(delta - 1.0) < 1e-16) break;
    }
    return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double regularizedGammaP(double a, double x) {
    if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
    if (x == 0.0) return 0.0;
    if (x < a + 1.0) return gammaSeries(a, x);
    return 1.0 - gammaContinuedFraction(a, x);
}

double regularizedGammaQ(double a, double x) {
    if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
    if (x == 0.0) return 1.0;
    if (x < a + 1.0) return 1.0 - gammaSeries(a, x);
    return gammaContinuedFraction(a, x);
}

double chiSquareSurvival(double statistic, double dof) {
    if (!(dof > 0.0) || !std::isfinite(statistic)) return std::numeric_limits<double>::quiet_NaN();
    return regularizedGammaQ(0.5 * dof, 0.5 * std::max(statistic, 0.0));
}

double sidakLevel(double alpha, int tests) {
    if (tests <= 1) return alpha;
    return -std::expm1(std::log1p(-alpha) / tests);
}

double normalUpperTail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

double normalUpperQuantile(double p) {
    if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("normalUpperQuantile: p must lie in (0, 1)");
    // Bisection on the monotone upper tail: 200 halvings of [-40, 40] reach double precision.
    double lo = -40.0, hi = 40.0;
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        double mid = 0.5 * (lo + hi);
        if (normalUpperTail(mid) > p) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

ChiSquareResult chiSquareTest(const std::vector<double>& observed, const std::vector<double>& expected,
                              double minExpected, double zeroCellTolerance,
                              const std::vector<double>& expectedVariance) {
    if (observed.size() != expected.size() || (!expectedVariance.empty() && expectedVariance.size() != expected.size()))
        throw std::invalid_argument("chiSquareTest: table sizes differ");
    double total = 0.0;
    for (double o : observed) total += o;
    ChiSquareResult r;
    double pooledObserved = 0.0, pooledExpected = 0.0, pooledVariance = 0.0;
    for (std::size_t i = 0; i < observed.size(); ++i) {
        double o = observed[i], e = expected[i];
        double v = expectedVariance.empty() ? 0.0 : expectedVariance[i];
        if (e == 0.0 && v == 0.0 && o > zeroCellTolerance * total) r.zeroCellReject = true;
        if (e < minExpected) {
            pooledObserved += o;
            pooledExpected += e;
            pooledVariance += v;
            ++r.cellsPooled;
        } else {
            r.statistic += (o - e) * (o - e) / (e + v);
            ++r.cellsUsed;
        }
    }
    if (pooledExpected > 0.0 || pooledVariance > 0.0) {
        ++r.cellsUsed;
        r.statistic += (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) /
                       (pooledExpected + pooledVariance);
    } else if (pooledObserved > zeroCellTolerance * total) {
        r.zeroCellReject = true;
    }
    r.dof = r.cellsUsed - 1;
    r.pValue = r.dof > 0 ? chiSquareSurvival(r.statistic, r.dof) : 1.0;
    if (r.zeroCellReject || !std::isfinite(r.pValue)) r.pValue = 0.0;
    return r;
}

MeanBound normalBound(double sum, double sumSquares, std::uint64_t n, double alpha) {
    MeanBound b;
    if (n == 0) return b;
    double count = static_cast<double>(n);
    b.mean = sum / count;
    double variance = n > 1 ? std::max(0.0, (sumSquares - count * b.mean * b.mean) / (count - 1.0)) : 0.0;
    b.standardError = std::sqrt(variance / count);
    double z = normalUpperQuantile(0.5 * alpha);
    b.lower = b.mean - z * b.standardError;
    b.upper = b.mean + z * b.standardError;
    return b;
}

double binomialCdf(int k, int n, double p) {
    if (k < 0) return 0.0;
    if (k >= n) return 1.0;
    double sum = 0.0;
    for (int i = 0; i <= k; ++i) {
        double logPmf = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                        i * std::log(p) + (n - i) * std::log1p(-p);
        sum += std::exp(logPmf);
    }
    return std::min(sum, 1.0);
}

int binomialUpperCount(int n, double p, double alpha) {
    for (int k = 0; k <= n; ++k)
        if (1.0 - binomialCdf(k, n, p) <= alpha) return k;
    return n;
}

int binomialLowerCount(int n, double p, double alpha) {
    for (int k = n; k >= 0; --k)
        if (binomialCdf(k - 1, n, p) <= alpha) return k;
    return 0;
}

}  // namespace shadecheck
