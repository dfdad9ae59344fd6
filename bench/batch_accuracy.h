// The error of a model's SIMD batch evaluation against its long double evaluation, over a
// direction grid that reaches grazing angles: the figure the batch benchmarks report and the
// quick test (bench/batch_accuracy_test.cpp) bounds, for whichever ISA's kernel the evaluator runs.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <xsimd/memory/xsimd_aligned_allocator.hpp>

#include "models/batch_eval.h"
#include "models/frame.h"
#include "models/parameters.h"

namespace shadecheck {

// Below this reference value (1/sr) an error is counted absolutely, not relatively: the polynomial
// pow flushes results below the smallest normal float to zero, and no image shows 2^-100 next to
// lobe values of order 1. Above it every float has its full 24-bit mantissa.
inline constexpr double kSmallestComparedValue = 0x1p-100;

struct BatchError {
    double maxRelative = 0;  // over grid points whose reference is ≥ kSmallestComparedValue
    double maxUlps = 0;      // the same, in units of the last place of the reference as a float
    double maxAbsoluteBelow = 0;  // over the others
    std::size_t compared = 0;
    Vec3<double> worstWi, worstWo;
    double worstValue = 0, worstReference = 0;
};

// Direction pairs in float: θi and θo on a grid that thickens toward the horizon (89.99° has
// cos θ = 1.7e-4), azimuth differences from the forward to the mirror configuration (Δφ = 180°
// with θi = θo puts h on the normal, the peak of every lobe here). The whole grid is padded with
// copies of its first pair to a multiple of 16 lanes.
struct ErrorGrid {
    std::vector<float, xsimd::aligned_allocator<float, 64>> wix, wiy, wiz, wox, woy, woz;

    ErrorGrid() {
        const double thetas[] = {0, 5, 15, 25, 35, 45, 55, 65, 75, 80, 85, 87, 88, 89, 89.5, 89.9, 89.99};
        const double deltaPhis[] = {0, 10, 30, 60, 90, 120, 150, 170, 179, 180};
        constexpr double kDegree = 3.14159265358979323846 / 180;
        constexpr double kPhiI = 37;  // off the axes, so no component is exactly zero by symmetry
        for (double thetaI : thetas)
            for (double thetaO : thetas)
                for (double deltaPhi : deltaPhis)
                    push(sphericalDirection(thetaI * kDegree, kPhiI * kDegree),
                         sphericalDirection(thetaO * kDegree, (kPhiI + deltaPhi) * kDegree));
        while (wix.size() % 16 != 0) push({wix[0], wiy[0], wiz[0]}, {wox[0], woy[0], woz[0]});
    }
    std::size_t size() const { return wix.size(); }
    DirectionArrays<float> wi() const { return {wix.data(), wiy.data(), wiz.data()}; }
    DirectionArrays<float> wo() const { return {wox.data(), woy.data(), woz.data()}; }

private:
    void push(const Vec3<double>& a, const Vec3<double>& b) {
        wix.push_back(float(a.x)), wiy.push_back(float(a.y)), wiz.push_back(float(a.z));
        wox.push_back(float(b.x)), woy.push_back(float(b.y)), woz.push_back(float(b.z));
    }
};

// Evaluates the batch on the grid and compares each green value with the model (`name`, at
// `values`, as `batch` was made) evaluated in long double on the same float directions (converted
// exactly), so the figure is the error of the formula in float arithmetic, not of rounding the
// directions. A non-finite batch value counts as infinite error.
inline BatchError measureBatchError(const BatchEvaluator& batch, std::string_view name, const ParameterSet& values) {
    static const ErrorGrid grid;
    std::vector<float, xsimd::aligned_allocator<float, 64>> out(grid.size());
    batch.evalGreen(grid.wi(), grid.wo(), out.data(), grid.size());
    const LongDoubleGreen reference = scalarLongDoubleGreen(name, values);
    BatchError e;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        Vec3<long double> wi{grid.wix[i], grid.wiy[i], grid.wiz[i]}, wo{grid.wox[i], grid.woy[i], grid.woz[i]};
        double ref = double(reference(wi, wo));
        double got = out[i];
        double absolute = std::isfinite(got) ? std::abs(got - ref) : std::numeric_limits<double>::infinity();
        if (std::abs(ref) < kSmallestComparedValue) {
            e.maxAbsoluteBelow = std::max(e.maxAbsoluteBelow, absolute);
            continue;
        }
        ++e.compared;
        double relative = absolute / std::abs(ref);
        if (relative > e.maxRelative) {
            e.maxRelative = relative;
            e.maxUlps = absolute / std::ldexp(1.0, std::ilogb(float(ref)) - 23);
            e.worstWi = vecCast<double>(wi), e.worstWo = vecCast<double>(wo);
            e.worstValue = got, e.worstReference = ref;
        }
    }
    return e;
}

}  // namespace shadecheck
