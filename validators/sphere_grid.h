// The (θ, φ) grid over the sphere of directions that both chi-square tests (sampling, and the
// differential check's two-sample test) bin sampled directions on: θ ∈ [0, π] and φ ∈ [0, 2π),
// each cut into equal steps.
#pragma once

#include <algorithm>
#include <cmath>

#include "models/scalar.h"
#include "models/vec.h"

namespace shadecheck {

struct SphereGrid {
    int thetaBins = 80;
    int phiBins = 160;

    int cells() const { return thetaBins * phiBins; }

    // The cell index of unit direction w, row-major in θ then φ. A direction on the horizon
    // (z = 0, which a sampler in a narrow precision returns where sin θ rounds to 1) belongs to the
    // row above it: a reflection lobe's support is the closed upper hemisphere.
    int cellOf(const Vec3<double>& w) const {
        const double theta = std::acos(std::clamp(w.z, -1.0, 1.0));
        double phi = std::atan2(w.y, w.x);
        if (phi < 0.0) phi += 2.0 * kPi<double>;
        const int row = w.z == 0.0 ? thetaBins / 2 - 1 : static_cast<int>(theta / kPi<double> * thetaBins);
        const int i = std::min(row, thetaBins - 1);
        const int j = std::min(static_cast<int>(phi / (2.0 * kPi<double>) * phiBins), phiBins - 1);
        return i * phiBins + j;
    }
};

}  // namespace shadecheck
