#include "validators/sampling.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <sstream>

#include "models/rng.h"
#include "validators/directions.h"
#include "validators/quadrature.h"
#include "validators/relative_error.h"
#include "validators/sample_block.h"
#include "validators/sphere_grid.h"
#include "validators/statistics.h"

namespace shadecheck {
namespace {

// The worst disagreement of one kind found among the samples, relative to what rounding allows
// where it was found.
struct Mismatch {
    double error = 0.0;    // at the worst sample
    double allowed = 1.0;  // there
    double ratio = 0.0;    // error / allowed: above 1 fails
    Vec3<double> wi;
    std::string what;
    void offer(double e, double allow, const Vec3<double>& w, const char* kind, double got, double want) {
        const double r = e / allow;
        if (!(r <= ratio)) {  // also takes NaN
            ratio = std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
            error = std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
            allowed = allow;
            wi = w;
            std::ostringstream s;
            s << kind << ": sample says " << got << ", eval/pdf say " << want;
            what = s.str();
        }
    }
    void merge(const Mismatch& o) {
        if (o.ratio > ratio) *this = o;
    }
};

// |a − b| relative to the larger, or to `floor` (the model's smallest normal number: below it
// its format holds too few bits for a relative error to mean anything).
double relativeDifference(double a, double b, double floor) {
    if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
    double scale = std::max({std::abs(a), std::abs(b), floor});
    return std::abs(a - b) / scale;
}

constexpr std::uint64_t kConsistencyStride = 4;

struct Tally {
    std::vector<double> counts;
    // Per cell: the sum and number of kPdfRoundings·u·(1 + κ) over the checked samples in it
    // (sampling.h); not gathered in double, where it is below 1e-12.
    std::vector<double> pdfRoundingSum, pdfRoundingCount;
    // Per cell: the sum of the samples' weights f·cosθi/pdf (the mean over the channels) and of
    // their squares, for the importance-sampled estimate of the cell's reflectance.
    std::vector<double> weightSum, weightSquareSum;
    std::uint64_t none = 0, delta = 0, continuous = 0, nonFinite = 0;
    double pdfMax = 0.0;
    Mismatch pdf, f, weight, deltaDirection, deltaWeight;
};

Tally drawSamples(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                  std::uint64_t samples, const SphereGrid& grid) {
    constexpr std::uint64_t kBlocks = 32;
    const double roundoff = unitRoundoff(model.precision()), normal = smallestNormal(model.precision());
    const double floor = std::max(1e-300, normal);
    const bool gatherConditions = model.precision() != DeclaredPrecision::Float64;
    // A sampler known by its samples only has no pdf(wi, wo): its records' densities are taken
    // as they are, and only f and the weight are checked.
    const bool pdfKnown = model.info().samplerDensity == SamplerDensity::Function;
    const double consistency = consistencyTolerance(model.precision());
    std::vector<Tally> parts(kBlocks);
    tbb::parallel_for(std::uint64_t(0), kBlocks, [&](std::uint64_t block) {
        Tally& t = parts[block];
        t.counts.assign(grid.cells(), 0.0);
        t.pdfRoundingSum.assign(grid.cells(), 0.0);
        t.pdfRoundingCount.assign(grid.cells(), 0.0);
        t.weightSum.assign(grid.cells(), 0.0);
        t.weightSquareSum.assign(grid.cells(), 0.0);
        const std::uint64_t begin = samples * block / kBlocks, end = samples * (block + 1) / kBlocks;
        // The block's samples in one batch, and the evaluations checking them in another.
        const std::vector<std::optional<BrdfSample<double>>> drawn = drawSampleBlock(model, wo, seed, begin, end);
        // The samples whose record is checked against eval and pdf, which evaluate them in batches.
        std::vector<BrdfSample<double>> checked;
        std::vector<int> checkedCells;
        std::vector<std::pair<Vec3<double>, Vec3<double>>> checkedPairs;
        for (std::uint64_t i = begin; i < end; ++i) {
            const std::optional<BrdfSample<double>>& s = drawn[i - begin];
            if (!s) {
                ++t.none;
                continue;
            }
            bool finite = std::isfinite(s->wi.x) && std::isfinite(s->wi.y) && std::isfinite(s->wi.z) &&
                          std::isfinite(s->pdf);
            if (!finite) {
                ++t.nonFinite;
                continue;
            }
            if (s->isDelta()) {
                ++t.delta;
                Vec3<double> mirror = reflectAboutNormal(wo);
                double off = length(s->wi - mirror);
                t.deltaDirection.offer(off, kDeltaDirectionRoundings * roundoff, s->wi,
                                       "delta direction distance from the mirror of wo", off, 0.0);
                for (int c = 0; c < 3; ++c)
                    t.deltaWeight.offer(relativeDifference(s->weight[c], s->f[c] * s->wi.z / s->pdf, floor), consistency,
                                        s->wi, "delta weight vs f cos/pdf", s->weight[c], s->f[c] * s->wi.z / s->pdf);
                continue;
            }
            ++t.continuous;
            const int cell = grid.cellOf(s->wi);
            t.counts[cell] += 1.0;
            const double weight = (s->weight.r + s->weight.g + s->weight.b) / 3.0;
            t.weightSum[cell] += weight;
            t.weightSquareSum[cell] += weight * weight;
            t.pdfMax = std::max(t.pdfMax, s->pdf);
            // The record is checked against eval and pdf on every kConsistencyStride-th sample:
            // still tens of thousands of directions per incidence, spread like the lobe.
            if (i % kConsistencyStride != 0) continue;
            checked.push_back(*s);
            checkedCells.push_back(cell);
            checkedPairs.emplace_back(s->wi, wo);
        }
        std::vector<double> pdfs(checked.size());
        if (pdfKnown) pdfs = model.pdfBatch(checkedPairs);
        else std::transform(checked.begin(), checked.end(), pdfs.begin(), [](const BrdfSample<double>& s) { return s.pdf; });
        const std::vector<Rgb<double>> evaluated = model.evalBatch(checkedPairs);
        // What the record and eval/pdf differ by, relative, per sample and channel. Whichever order
        // the model forms f·cosθi/pdf in, an intermediate below the smallest normal n of its
        // format is held only to u·n absolutely: f·cosθi so (u·n/pdf in the weight), or cosθi/pdf
        // so (u·n·f in the weight).
        struct Difference {
            double pdf;
            Rgb<double> f, weight, expectedWeight;
        };
        std::vector<Difference> differences(checked.size());
        for (std::size_t k = 0; k < checked.size(); ++k) {
            const BrdfSample<double>& s = checked[k];
            const double pdf = pdfs[k];
            Difference& d = differences[k];
            d.pdf = relativeDifference(s.pdf, pdf, floor);
            for (int c = 0; c < 3; ++c) {
                const double weightFloor =
                    std::max({floor, pdf > 0.0 ? normal / pdf : 0.0, normal * std::abs(evaluated[k][c])});
                d.f[c] = relativeDifference(s.f[c], evaluated[k][c], floor);
                d.expectedWeight[c] = pdf > 0.0 ? evaluated[k][c] * s.wi.z / pdf : std::numeric_limits<double>::infinity();
                d.weight[c] = relativeDifference(s.weight[c], d.expectedWeight[c], weightFloor);
            }
        }
        // Below float64 the allowance grows with the condition of pdf and f there (sampling.h),
        // measured from their values at six perturbed inputs: pdf's at every checked sample (its
        // rounding also widens the chi-square's cells), f's only where a record's f or weight
        // differs by more than the tolerance, as most records hold eval's own value.
        std::vector<double> pdfKappa(checked.size(), 0.0);
        std::vector<Rgb<double>> fKappa(checked.size(), Rgb<double>(0.0));
        if (gatherConditions) {
            const std::vector<std::pair<Vec3<double>, Vec3<double>>> perturbed =
                roundingPerturbations(checkedPairs, 4.0 * roundoff);
            const std::vector<double> perturbedPdfs = pdfKnown ? model.pdfBatch(perturbed) : std::vector<double>();
            std::vector<std::size_t> unsettled;
            std::vector<std::pair<Vec3<double>, Vec3<double>>> perturbedAgain;
            for (std::size_t k = 0; k < checked.size(); ++k) {
                const double pdf = pdfs[k];
                if (pdfKnown && std::isfinite(pdf) && pdf > 0.0) {
                    pdfKappa[k] = pdfConditionOf(std::span(perturbedPdfs).subspan(6 * k, 6), pdf, normal, 4.0 * roundoff);
                    t.pdfRoundingSum[checkedCells[k]] += kPdfRoundings * roundoff * (1.0 + pdfKappa[k]);
                    t.pdfRoundingCount[checkedCells[k]] += 1.0;
                }
                const Difference& d = differences[k];
                const double weightAllowed = consistency * (1.0 + pdfKappa[k]);
                bool beyond = false;
                for (int c = 0; c < 3; ++c) beyond = beyond || !(d.f[c] <= consistency) || !(d.weight[c] <= weightAllowed);
                if (!beyond) continue;
                unsettled.push_back(k);
                perturbedAgain.insert(perturbedAgain.end(), perturbed.begin() + static_cast<std::ptrdiff_t>(6 * k),
                                      perturbed.begin() + static_cast<std::ptrdiff_t>(6 * k + 6));
            }
            const std::vector<Rgb<double>> perturbedValues = model.evalBatch(perturbedAgain);
            for (std::size_t j = 0; j < unsettled.size(); ++j) {
                const std::size_t k = unsettled[j];
                fKappa[k] = evalConditionOf(std::span(perturbedValues).subspan(6 * j, 6), evaluated[k], normal, 4.0 * roundoff);
            }
        }
        for (std::size_t k = 0; k < checked.size(); ++k) {
            const BrdfSample<double>& s = checked[k];
            const Difference& d = differences[k];
            t.pdf.offer(d.pdf, consistency * (1.0 + pdfKappa[k]), s.wi, "pdf", s.pdf, pdfs[k]);
            for (int c = 0; c < 3; ++c) {
                t.f.offer(d.f[c], consistency * (1.0 + fKappa[k][c]), s.wi, "f", s.f[c], evaluated[k][c]);
                t.weight.offer(d.weight[c], consistency * (1.0 + fKappa[k][c] + pdfKappa[k]), s.wi, "weight vs eval cos/pdf",
                               s.weight[c], d.expectedWeight[c]);
            }
        }
    });
    Tally total = std::move(parts[0]);
    for (std::uint64_t b = 1; b < kBlocks; ++b) {
        const Tally& t = parts[b];
        for (int c = 0; c < grid.cells(); ++c) {
            total.counts[c] += t.counts[c];
            total.pdfRoundingSum[c] += t.pdfRoundingSum[c];
            total.pdfRoundingCount[c] += t.pdfRoundingCount[c];
            total.weightSum[c] += t.weightSum[c];
            total.weightSquareSum[c] += t.weightSquareSum[c];
        }
        total.none += t.none;
        total.delta += t.delta;
        total.continuous += t.continuous;
        total.nonFinite += t.nonFinite;
        total.pdfMax = std::max(total.pdfMax, t.pdfMax);
        total.pdf.merge(t.pdf);
        total.f.merge(t.f);
        total.weight.merge(t.weight);
        total.deltaDirection.merge(t.deltaDirection);
        total.deltaWeight.merge(t.deltaWeight);
    }
    return total;
}

// ∫cell g dω for every cell (g the pdf, or a sampler known by its samples only the reflectance
// density mean(f)·cosθi), adaptively: each cell is integrated with the 3- and 4-point
// Gauss-Legendre rules on m×m sub-cells, doubling m until the two agree to
// a tolerance set by the cell's expected count (below); the last difference is kept as the cell's quadrature
// uncertainty. Discontinuities (the edge of a lobe clipped by max(0, ·), the horizon) converge
// slowly and keep a visible uncertainty; smooth cells settle at m = 1 or 2. Cells that hold
// samples start at a quarter of the lobe width (the lobe's solid angle is about 1/pdfMax, its
// width 1/√pdfMax), so a narrow lobe is not missed between the nodes.
// A lobe that needs more than 64 subdivisions per cell (narrower than 1/16 of a 2.25° cell:
// roughness ≲ 2e-3, exponents ≳ 1e5) is, for this grid, a delta: its table is not resolved and
// the chi-square and integral are reported but do not decide; the per-sample checks still do.
constexpr double kMaxSubdivisions = 64.0;
// Adaptive refinement of cells with an unresolved kink or edge stops here; what is left is
// carried as the cell's quadrature uncertainty.
constexpr int kMaxAdaptiveSubdivisions = 16;

struct ExpectedTable {
    std::vector<double> probability;
    std::vector<double> uncertainty;
    int subdivisions = 1;  // the starting m of the cells that hold samples
    bool resolved = true;
};

// The most quadrature nodes one round evaluates at once (48 bytes each as direction pairs).
constexpr std::size_t kMaxNodesPerRound = std::size_t(1) << 14;
// Pairs per pdfBatch call: the batches of a round are evaluated in parallel.
constexpr std::size_t kPdfBatch = std::size_t(1) << 12;

using DirectionPairs = std::span<const std::pair<Vec3<double>, Vec3<double>>>;

// What a cell integrates, evaluated over a batch of (wi, wo) pairs.
enum class Integrand { Pdf, Reflectance };

std::vector<double> integrandAt(const ModelHandle& model, Integrand integrand, DirectionPairs pairs) {
    if (integrand == Integrand::Pdf) return model.pdfBatch(pairs);
    const std::vector<Rgb<double>> f = model.evalBatch(pairs);
    std::vector<double> values(pairs.size());
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const double cosThetaI = pairs[k].first.z;
        values[k] = cosThetaI > 0.0 ? (f[k].r + f[k].g + f[k].b) / 3.0 * cosThetaI : 0.0;
    }
    return values;
}

// The integrand at every pair, in batches evaluated in parallel (a shader model runs one dispatch
// per batch).
std::vector<double> valuesAt(const ModelHandle& model, Integrand integrand,
                             const std::vector<std::pair<Vec3<double>, Vec3<double>>>& pairs) {
    std::vector<double> values(pairs.size());
    const std::size_t batches = (pairs.size() + kPdfBatch - 1) / kPdfBatch;
    tbb::parallel_for(std::size_t(0), batches, [&](std::size_t b) {
        const std::size_t begin = b * kPdfBatch, count = std::min(kPdfBatch, pairs.size() - begin);
        const std::vector<double> batch = integrandAt(model, integrand, std::span(pairs).subspan(begin, count));
        std::copy(batch.begin(), batch.end(), values.begin() + static_cast<std::ptrdiff_t>(begin));
    });
    return values;
}

ExpectedTable integrateCells(const ModelHandle& model, Integrand integrand, const Vec3<double>& wo,
                             const SphereGrid& grid, const std::vector<double>& counts, double pdfMax,
                             double absoluteTolerance) {
    ExpectedTable table;
    table.probability.assign(grid.cells(), 0.0);
    table.uncertainty.assign(grid.cells(), 0.0);
    const double dTheta = kPi<double> / grid.thetaBins, dPhi = 2.0 * kPi<double> / grid.phiBins;
    const GaussLegendreRule rule(3), higher(4);
    double wanted = 1.0;
    if (pdfMax > 0.0) wanted = std::max(1.0, std::ceil(4.0 * dTheta * std::sqrt(pdfMax)));
    table.subdivisions = static_cast<int>(std::min(wanted, kMaxSubdivisions));
    table.resolved = wanted <= kMaxSubdivisions;
    auto quadrature = [&](int c, int m, const GaussLegendreRule& r) {
        const int i = c / grid.phiBins, j = c % grid.phiBins;
        return CellQuadrature{i * dTheta, (i + 1) * dTheta, j * dPhi, (j + 1) * dPhi, m, &r};
    };
    // Every cell is refined in rounds, all the cells of a round evaluating their nodes (the 3-
    // and the 4-point rule on the same m×m sub-cells) together: their difference estimates the
    // error of the 3-point value, and the 4-point value is kept once they agree.
    std::vector<int> subdivisions(grid.cells());
    std::vector<int> active;
    for (int c = 0; c < grid.cells(); ++c) {
        subdivisions[c] = counts[c] > 0.0 ? table.subdivisions : 1;
        active.push_back(c);
    }
    while (!active.empty()) {
        std::vector<int> next;
        for (std::size_t first = 0; first < active.size();) {
            // As many cells as kMaxNodesPerRound holds (at least one), their nodes' offsets.
            std::vector<std::size_t> offsets{0};
            std::size_t last = first;
            for (; last < active.size(); ++last) {
                const int c = active[last], m = subdivisions[c];
                const std::size_t nodes = quadrature(c, m, rule).nodeCount() + quadrature(c, m, higher).nodeCount();
                if (last > first && offsets.back() + nodes > kMaxNodesPerRound) break;
                offsets.push_back(offsets.back() + nodes);
            }
            std::vector<std::pair<Vec3<double>, Vec3<double>>> pairs(offsets.back());
            tbb::parallel_for(first, last, [&](std::size_t k) {
                const int c = active[k], m = subdivisions[c];
                std::size_t at = offsets[k - first];
                auto store = [&](const Vec3<double>& wi) { pairs[at++] = {wi, wo}; };
                quadrature(c, m, rule).forEachNode(store);
                quadrature(c, m, higher).forEachNode(store);
            });
            const std::vector<double> values = valuesAt(model, integrand, pairs);
            std::vector<char> refine(last - first, 0);
            tbb::parallel_for(first, last, [&](std::size_t k) {
                const int c = active[k], m = subdivisions[c];
                const CellQuadrature low = quadrature(c, m, rule), high = quadrature(c, m, higher);
                const std::span<const double> at = std::span(values).subspan(offsets[k - first]);
                const double current = high.weightedSum(at.subspan(low.nodeCount()));
                const double difference = std::abs(current - low.weightedSum(at));
                table.probability[c] = current;
                table.uncertainty[c] = difference;
                // A cell that holds samples but integrates to 0 is a sliver of the lobe between
                // the nodes: refine it to the end rather than accept the 0.
                const bool missed = counts[c] > 0.0 && current == 0.0;
                // An error δ in an expected count E adds about δ²/E to the statistic: δ ≤
                // 0.1·√E (and ≤ 0.1 sample) keeps that below 0.01 per cell.
                const double tolerance =
                    absoluteTolerance * std::max(1.0, std::sqrt(std::abs(current) / absoluteTolerance * 0.1));
                const bool settled = !missed && (difference <= tolerance || m >= kMaxAdaptiveSubdivisions);
                refine[k - first] = !settled && 2 * m <= 2 * static_cast<int>(kMaxSubdivisions);
            });
            for (std::size_t k = first; k < last; ++k)
                if (refine[k - first]) {
                    subdivisions[active[k]] *= 2;
                    next.push_back(active[k]);
                }
            first = last;
        }
        active = std::move(next);
    }
    return table;
}

struct IncidenceOutcome {
    Vec3<double> wo;
    Tally tally;
    ExpectedTable table;
    ChiSquareResult chi;
    double pdfIntegral = 0.0;
    double sampledFraction = 0.0;
    double integralAllowed = 0.0;
    std::string topCells;
};

// Per θ row of the grid, the share of a cell's mass that rounding in precision u may move across
// its edges (kSampleRoundings in sampling.h).
std::vector<double> roundingSharePerRow(const SphereGrid& grid, double u) {
    const double dTheta = kPi<double> / grid.thetaBins, dPhi = 2.0 * kPi<double> / grid.phiBins;
    const double ku = kSampleRoundings * u, resolution = std::sqrt(ku);
    std::vector<double> share(grid.thetaBins);
    for (int i = 0; i < grid.thetaBins; ++i) {
        const double theta = (i + 0.5) * dTheta, sinTheta = std::sin(theta);
        const double rTheta = ku / std::max(std::abs(sinTheta * std::cos(theta)), resolution);
        const double rPhi = ku / std::max(sinTheta, resolution);
        share[i] = std::min(1.0, rTheta / dTheta + rPhi / (sinTheta * dPhi));
    }
    return share;
}

IncidenceOutcome runIncidence(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                              std::uint64_t samples, const SphereGrid& grid, double alpha) {
    IncidenceOutcome out;
    out.wo = wo;
    out.tally = drawSamples(model, wo, seed, samples, grid);
    // A tenth of a sample per cell: an error that adds at most 0.01/5 to a cell's chi-square.
    out.table = integrateCells(model, Integrand::Pdf, wo, grid, out.tally.counts, out.tally.pdfMax,
                               0.1 / static_cast<double>(samples));
    const double n = static_cast<double>(samples);
    std::vector<double> expected(grid.cells()), expectedVariance(grid.cells());
    double integralUncertainty = 0.0;
    const std::vector<double> sampleRoundingShare = roundingSharePerRow(grid, unitRoundoff(model.precision()));
    // The pdf's rounding per cell: the mean over the cell's checked samples, or over all of them
    // in a cell that holds none.
    const Tally& t = out.tally;
    double roundingSum = 0.0, roundingCount = 0.0;
    for (int c = 0; c < grid.cells(); ++c) {
        roundingSum += t.pdfRoundingSum[c];
        roundingCount += t.pdfRoundingCount[c];
    }
    std::vector<double> pdfRounding(grid.cells(), roundingCount > 0.0 ? roundingSum / roundingCount : 0.0);
    for (int c = 0; c < grid.cells(); ++c)
        if (t.pdfRoundingCount[c] > 0.0) pdfRounding[c] = t.pdfRoundingSum[c] / t.pdfRoundingCount[c];
    double integralRounding = 0.0;
    for (int c = 0; c < grid.cells(); ++c) {
        expected[c] = out.table.probability[c] * n;
        const double sampleRounding = sampleRoundingShare[c / grid.phiBins] * expected[c];
        expectedVariance[c] = sqr(out.table.uncertainty[c] * n) + sqr(sampleRounding) + sqr(pdfRounding[c] * expected[c]);
        out.pdfIntegral += out.table.probability[c];
        integralUncertainty += out.table.uncertainty[c];
        integralRounding += std::min(1.0, pdfRounding[c]) * out.table.probability[c];
    }
    integralUncertainty += integralRounding;
    out.sampledFraction = static_cast<double>(out.tally.continuous) / n;
    // One more category for the draws that are not continuous samples (none, delta): the table
    // is then the full multinomial of the N draws, and a pdf that does not integrate to the
    // sampled fraction shows in the chi-square as well as in the integral check.
    std::vector<double> observed = out.tally.counts;
    observed.push_back(static_cast<double>(out.tally.none + out.tally.delta + out.tally.nonFinite));
    expected.push_back(std::max(0.0, n * (1.0 - out.pdfIntegral)));
    expectedVariance.push_back(sqr(integralUncertainty * n));
    out.chi = chiSquareTest(observed, expected, kMinExpectedCount, 1e-5, expectedVariance);
    // The three cells that contribute most to the statistic, for the report.
    std::vector<std::pair<double, int>> contributions;
    for (int c = 0; c < grid.cells(); ++c)
        if (expected[c] >= kMinExpectedCount)
            contributions.push_back({sqr(observed[c] - expected[c]) / expected[c], c});
    std::partial_sort(contributions.begin(), contributions.begin() + std::min<std::size_t>(3, contributions.size()),
                      contributions.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::ostringstream top;
    for (std::size_t k = 0; k < std::min<std::size_t>(3, contributions.size()); ++k) {
        int c = contributions[k].second;
        top << (k ? ", " : "") << "cell(theta " << (c / grid.phiBins + 0.5) * 180.0 / grid.thetaBins << " deg, phi "
            << (c % grid.phiBins + 0.5) * 360.0 / grid.phiBins << " deg) observed " << observed[c] << " expected "
            << expected[c];
    }
    out.topCells = top.str();
    double f = out.sampledFraction;
    out.integralAllowed = normalUpperQuantile(0.5 * alpha) * std::sqrt(std::max(f * (1.0 - f), 0.0) / n) +
                          kPdfIntegralTolerance + integralUncertainty;
    return out;
}

// Fails the result on each of `checks` beyond its allowance at incidence wo, and on non-finite
// samples; the first failure found is the result's worst case.
void reportRecordChecks(const Tally& t, std::initializer_list<const Mismatch*> checks, const Vec3<double>& wo,
                        ValidationResult& r, bool& deterministicOk) {
    for (const Mismatch* mismatch : checks) {
        if (mismatch->ratio <= 1.0) continue;
        if (deterministicOk) r.worst = {mismatch->wi, wo, "", mismatch->what};
        deterministicOk = false;
        std::ostringstream e;
        e << "wo=" << wo << ": " << mismatch->what << " (relative error " << mismatch->error << " > " << mismatch->allowed
          << ")";
        r.notes.push_back(e.str());
    }
    if (t.nonFinite > 0) {
        deterministicOk = false;
        std::ostringstream e;
        e << "wo=" << wo << ": " << t.nonFinite << " non-finite samples";
        r.notes.push_back(e.str());
    }
}

// The verdict of either test from its smallest p-value and its two kinds of check, with its grid.
void finishResult(ValidationResult& r, double minP, bool statisticalOk, bool deterministicOk, const SphereGrid& grid) {
    r.figure = minP;
    r.holds = statisticalOk && deterministicOk;
    r.statisticalFailure = deterministicOk && !statisticalOk;
    r.measures.push_back({"grid theta bins", static_cast<double>(grid.thetaBins)});
    r.measures.push_back({"grid phi bins", static_cast<double>(grid.phiBins)});
    decide(r);
}

// The pilot draw that chooses the regions of the samples-only test is this share of its samples.
constexpr std::uint64_t kPilotShare = 4;

// One incidence of a sampler known by its samples only (sampling.h): each tested region's
// importance-sampled reflectance against its quadrature.
struct ReflectanceOutcome {
    Tally tally;
    ExpectedTable table;  // ∫cell mean(f)·cosθi dω
    double pValue = 1.0;  // the smallest two-sided p-value of the tests, Šidák-corrected over them
    int tests = 0;
    std::string worst;    // the region that gave it
    double estimate = 0.0, quadrature = 0.0;  // over the upper hemisphere
};

// The count per cell of `samples` draws from an independent stream: which cells are tested alone
// is decided from these, not from the tested samples (whose own counts would select the cells
// that fluctuated up and pool those that fluctuated down: measured, z of 4.3 on correct samplers).
std::vector<double> pilotCounts(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                                std::uint64_t samples, const SphereGrid& grid) {
    std::vector<double> counts(grid.cells(), 0.0);
    for (const std::optional<BrdfSample<double>>& s : drawSampleBlock(model, wo, seed, 0, samples))
        if (s && !s->isDelta() && std::isfinite(s->wi.x) && std::isfinite(s->wi.y) && std::isfinite(s->wi.z))
            counts[grid.cellOf(s->wi)] += 1.0;
    return counts;
}

ReflectanceOutcome runReflectanceIncidence(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                                           std::uint64_t samples, const SphereGrid& grid) {
    ReflectanceOutcome out;
    const std::uint64_t pilotSamples = samples / kPilotShare;
    const std::vector<double> pilot = pilotCounts(model, wo, hashCombine(seed, hashString("regions")), pilotSamples, grid);
    out.tally = drawSamples(model, wo, seed, samples, grid);
    out.table = integrateCells(model, Integrand::Reflectance, wo, grid, out.tally.counts, out.tally.pdfMax,
                               0.1 / static_cast<double>(samples));
    const double n = static_cast<double>(samples);
    const double rounding = consistencyTolerance(model.precision());
    struct Region {
        std::string name;
        double count = 0.0, sum = 0.0, squares = 0.0, quadrature = 0.0, uncertainty = 0.0;
        void add(const Tally& t, const ExpectedTable& table, int c) {
            count += t.counts[c];
            sum += t.weightSum[c];
            squares += t.weightSquareSum[c];
            quadrature += table.probability[c];
            uncertainty += table.uncertainty[c];
        }
    };
    std::vector<Region> regions;
    double pooledPilot = 0.0;  // the pooled cells' pilot count: whether they are tested, decided as for a cell
    Region pooled{"the cells expected to hold fewer than " + std::to_string(static_cast<int>(kMinSamplesPerRegion)) +
                  " samples"};
    Region hemisphere{"the upper hemisphere"};
    for (int c = 0; c < grid.cells() / 2; ++c) {  // the upper rows
        hemisphere.add(out.tally, out.table, c);
        if (pilot[c] * static_cast<double>(kPilotShare) >= kMinSamplesPerRegion) {
            std::ostringstream name;
            name << "cell(theta " << (c / grid.phiBins + 0.5) * 180.0 / grid.thetaBins << " deg, phi "
                 << (c % grid.phiBins + 0.5) * 360.0 / grid.phiBins << " deg)";
            regions.push_back({name.str()});
            regions.back().add(out.tally, out.table, c);
        } else {
            pooled.add(out.tally, out.table, c);
            pooledPilot += pilot[c];
        }
    }
    if (pooledPilot * static_cast<double>(kPilotShare) >= kMinSamplesPerRegion) regions.push_back(pooled);
    regions.push_back(hemisphere);
    out.estimate = hemisphere.sum / n;
    out.quadrature = hemisphere.quadrature;
    double minP = 1.0;
    for (const Region& region : regions) {
        // The estimate's variance if its mean is the quadrature A: (E[X²] − A²)/N, with X the
        // weight in the region (0 outside) and E[X²] = A·E[w²]/E[w] over the region's samples.
        // The plain sample variance would shrink with a low count and inflate the z of low
        // estimates (measured: GGX rejected 3 times in 100 at 0.01, 18 at 0.1); the ratio
        // E[w²]/E[w] hardly depends on the count. The quadrature's uncertainty and the records'
        // rounding (correlated over the region) are further standard deviations.
        const double mean = region.sum / n;
        const double expected = std::max(region.quadrature, 0.0);
        const double secondMoment = region.sum > 0.0 ? expected * region.squares / region.sum : 0.0;
        const double variance = std::max(0.0, secondMoment - expected * expected) / n;
        const double sd = std::sqrt(variance + sqr(region.uncertainty) + sqr(rounding * region.quadrature));
        const double difference = std::abs(mean - region.quadrature);
        const double z = difference == 0.0 ? 0.0 : difference / sd;
        const double p = std::isfinite(z) ? std::min(1.0, 2.0 * normalUpperTail(z)) : 0.0;
        if (p < minP || out.worst.empty()) {
            minP = std::min(minP, p);
            std::ostringstream s;
            s << region.name << ": estimate " << mean << " from " << region.count
              << " samples, quadrature " << region.quadrature << " +- " << sd << ", z = " << z;
            out.worst = s.str();
        }
    }
    out.tests = static_cast<int>(regions.size());
    out.pValue = -std::expm1(static_cast<double>(out.tests) * std::log1p(-minP));
    return out;
}

// The sampling validator for a sampler known by its samples only (sampling.h).
ValidationResult validateSamplingFromSamples(const ModelHandle& model, const ValidatorConfig& config,
                                             const std::vector<Vec3<double>>& wos) {
    ValidationResult r;
    r.validator = "sampling";
    r.claimed = true;
    r.figureName = "min p-value over incidences (reflectance per cell, importance-sampled vs quadrature)";
    const bool strict = config.strict || config.tier == Tier::Full;
    const SphereGrid grid = strict ? kReflectanceGridStrict : kReflectanceGridLoose;
    const std::uint64_t samples = static_cast<std::uint64_t>((strict ? 1e6 : 2e4) * config.sampleScale);
    const double alpha = sidakLevel(kSamplingSignificance, static_cast<int>(wos.size()));
    r.threshold = alpha;
    {
        std::ostringstream t;
        t << ">= " << alpha << " (0.01 Sidak-corrected over " << wos.size() << " incidences)";
        r.thresholdText = t.str();
    }
    r.notes.push_back("the sampler reports its density only at its samples (no pdf(wi, wo)): each cell's reflectance "
                      "estimated from the samples, mean of f cos/pdf, is compared with its quadrature");
    bool statisticalOk = true, deterministicOk = true;
    double minP = 1.0;
    for (std::size_t k = 0; k < wos.size(); ++k) {
        const ReflectanceOutcome out = runReflectanceIncidence(model, wos[k], hashCombine(config.seed, k), samples, grid);
        r.samples += samples + samples / kPilotShare;
        const Tally& t = out.tally;
        const bool gated = out.table.resolved;
        statisticalOk = statisticalOk && (out.pValue >= alpha || !gated);
        std::ostringstream m;
        m << "wo=" << wos[k] << ": p=" << out.pValue << " over " << out.tests << " regions; reflectance estimate "
          << out.estimate << " vs quadrature " << out.quadrature << "; least likely: " << out.worst;
        if (!gated) m << "; lobe narrower than this grid resolves: reported, not gated";
        r.notes.push_back(m.str());
        r.measures.push_back({"p-value at incidence " + std::to_string(k), out.pValue});
        r.measures.push_back({"reflectance estimate at incidence " + std::to_string(k), out.estimate});
        r.measures.push_back({"reflectance quadrature at incidence " + std::to_string(k), out.quadrature});
        reportRecordChecks(t, {&t.f, &t.weight}, wos[k], r, deterministicOk);
        if (k == 0 || out.pValue < minP) {
            minP = std::min(minP, out.pValue);
            if (deterministicOk) r.worst = {{}, wos[k], "", gated && out.pValue < alpha ? out.worst : "lowest p-value"};
            Curve estimated{"reflectance per theta bin, importance-sampled", "theta (deg)", "f cos/pdf", {}, {}, {}, {}};
            Curve integrated{"reflectance per theta bin, quadrature", "theta (deg)", "f cos", {}, {}, {}, {}};
            for (int i = 0; i < grid.thetaBins / 2; ++i) {
                double e = 0.0, q = 0.0;
                for (int j = 0; j < grid.phiBins; ++j) {
                    e += t.weightSum[i * grid.phiBins + j] / static_cast<double>(samples);
                    q += out.table.probability[i * grid.phiBins + j];
                }
                const double theta = (i + 0.5) * 180.0 / grid.thetaBins;
                estimated.x.push_back(theta);
                estimated.y.push_back(e);
                integrated.x.push_back(theta);
                integrated.y.push_back(q);
            }
            r.curves = {estimated, integrated};
        }
    }
    finishResult(r, minP, statisticalOk, deterministicOk, grid);
    return r;
}

std::vector<Vec3<double>> incidences(Tier tier) {
    // A grazing incidence is always included: cosθo = 0.01 (Falcor's z = 0.01), θo ≈ 89.43°.
    if (tier == Tier::Quick) return {directionAtDegrees(37.0, 20.0), directionFromCosine(0.01, 1.1)};
    return {directionAtDegrees(0.0, 0.0),  directionAtDegrees(30.0, 20.0), directionAtDegrees(60.0, 200.0),
            directionAtDegrees(80.0, 75.0), directionFromCosine(0.01, 1.1),  directionFromCosine(0.001, 3.0)};
}

}  // namespace

double samplingPValue(const ModelHandle& model, const Vec3<double>& wo, std::uint64_t seed,
                      std::uint64_t samples, int thetaBins) {
    SphereGrid grid{thetaBins, 2 * thetaBins};
    return runIncidence(model, wo, seed, samples, grid, kSamplingSignificance).chi.pValue;
}

ValidationResult validateSampling(const ModelHandle& model, const ValidatorConfig& config) {
    const std::vector<Vec3<double>> wos = incidences(config.tier);
    if (model.info().samplerDensity == SamplerDensity::AtSamplesOnly) return validateSamplingFromSamples(model, config, wos);
    ValidationResult r;
    r.validator = "sampling";
    r.claimed = true;
    r.figureName = "min chi-square p-value over incidences";

    const bool strict = config.strict || config.tier == Tier::Full;
    // The strict test (typical preset, or the full tier): 80×160 as pbrt-v4, 1e6 samples; the
    // quick tier's other presets: 2e4 samples on 20×40 (about 50 per hemisphere cell, well
    // above the pooling threshold). The full tier's typical preset: 160×320 and 4e6 samples.
    struct TestSize {
        SphereGrid grid;
        double samples;
    };
    constexpr TestSize kLoose{{20, 40}, 2e4}, kStrict{{80, 160}, 1e6}, kFullTypical{{160, 320}, 4e6};
    const TestSize size = config.tier == Tier::Full && config.strict ? kFullTypical : strict ? kStrict : kLoose;
    const SphereGrid grid = size.grid;
    const double base = size.samples;
    const std::uint64_t samples = static_cast<std::uint64_t>(base * config.sampleScale);
    const double alpha = sidakLevel(kSamplingSignificance, static_cast<int>(wos.size()));
    r.threshold = alpha;
    {
        std::ostringstream t;
        t << ">= " << alpha << " (0.01 Sidak-corrected over " << wos.size() << " incidences)";
        r.thresholdText = t.str();
    }

    bool statisticalOk = true, deterministicOk = true;
    double minP = 1.0;
    std::size_t worstIncidence = 0;
    for (std::size_t k = 0; k < wos.size(); ++k) {
        IncidenceOutcome out = runIncidence(model, wos[k], hashCombine(config.seed, k), samples, grid, alpha);
        r.samples += samples;
        const Tally& t = out.tally;
        std::ostringstream m;
        m << "wo=" << wos[k] << ": ";
        double p = out.chi.pValue;
        bool chiOk = p >= alpha || !out.table.resolved;
        bool integralOk = std::abs(out.pdfIntegral - out.sampledFraction) <= out.integralAllowed || !out.table.resolved;
        statisticalOk = statisticalOk && chiOk && integralOk;
        m << "chi2=" << out.chi.statistic << " dof=" << out.chi.dof << " p=" << p
          << (out.chi.zeroCellReject ? " (samples where pdf = 0)" : "") << "; integral of pdf " << out.pdfIntegral
          << " vs sampled fraction " << out.sampledFraction << " (allowed " << out.integralAllowed << ")";
        if (!out.table.resolved)
            m << "; lobe narrower than this grid resolves: chi-square and integral reported, not gated";
        if (!out.topCells.empty()) m << "; largest contributions: " << out.topCells;
        r.notes.push_back(m.str());
        r.measures.push_back({"p-value at incidence " + std::to_string(k), p});
        r.measures.push_back({"pdf integral at incidence " + std::to_string(k), out.pdfIntegral});
        r.measures.push_back({"max weight mismatch at incidence " + std::to_string(k), t.weight.error});

        reportRecordChecks(t, {&t.pdf, &t.f, &t.weight, &t.deltaDirection, &t.deltaWeight}, wos[k], r, deterministicOk);
        if (k == 0 || p < minP) {
            minP = std::min(minP, p);
            worstIncidence = k;
            // The observed/expected table, summarised per θ bin, for the report.
            Curve observed{"chi-square observed per theta bin", "theta (deg)", "samples", {}, {}, {}, {}};
            Curve expected{"chi-square expected per theta bin", "theta (deg)", "samples", {}, {}, {}, {}};
            for (int i = 0; i < grid.thetaBins; ++i) {
                double o = 0.0, e = 0.0;
                for (int j = 0; j < grid.phiBins; ++j) {
                    o += t.counts[i * grid.phiBins + j];
                    e += out.table.probability[i * grid.phiBins + j] * static_cast<double>(samples);
                }
                double theta = (i + 0.5) * 180.0 / grid.thetaBins;
                observed.x.push_back(theta);
                observed.y.push_back(o);
                expected.x.push_back(theta);
                expected.y.push_back(e);
            }
            r.curves = {observed, expected};
        }
        if ((!chiOk || !integralOk) && deterministicOk) {
            r.worst.wo = wos[k];
            r.worst.what = !chiOk ? "chi-square rejects" : "pdf does not integrate to the sampled fraction";
        }
    }
    if (deterministicOk && statisticalOk) {
        r.worst.wo = wos[worstIncidence];
        r.worst.what = "lowest p-value";
    }
    finishResult(r, minP, statisticalOk, deterministicOk, grid);
    return r;
}

}  // namespace shadecheck
