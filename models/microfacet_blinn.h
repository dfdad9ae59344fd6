// Blinn's cosine-power microfacet distribution (Blinn 1977, "Models of Light Reflection for
// Computer Synthesized Pictures", SIGGRAPH 11(2), distribution D1 = cos^c1 θh), normalised so
// that ∫ D cosθh dωh = 1: D = (n + 2)/(2π) cos^n θh (Walter et al. 2007, EGSR, eq. 30).
//
// Its Smith Λ has no closed form. As Walter et al. 2007 §5.2 suggest, it is approximated by the
// exact Beckmann Λ at the matching roughness α = sqrt(2/(n + 2)) (the two distributions agree in
// the limit of large n), so Smith masking with this distribution satisfies Heitz's projected-area
// identity only approximately. Visible-normal sampling is therefore not offered: sampling draws
// h from D(h) cosθh, which is exact.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "models/microfacet_beckmann.h"
#include "models/parameters.h"
#include "models/warps.h"

namespace shadecheck {

template <typename T>
struct BlinnCosinePowerDistribution {
    using Scalar = T;
    static constexpr std::string_view kName = "blinn";
    static constexpr std::string_view kCitation =
        "Blinn 1977, SIGGRAPH 11(2), D1 normalised as Walter et al. 2007 eq. 30";
    static constexpr bool kSamplesVisibleNormals = false;

    T exponent = T(32);

    static std::vector<ParameterSpec> schema() {
        return {{"ke", ParameterKind::Scalar, 0.0, 1e6, Rgb<double>(32.0),
                 "cosine-power exponent n of D = (n+2)/(2 pi) cos^n(theta_h)"}};
    }
    static BlinnCosinePowerDistribution fromParameters(const ParameterSet& p) {
        return {convertScalar<T>(p.scalar("ke"))};
    }

    // Walter 2007 §5.2: the Beckmann roughness with the same behaviour near the normal.
    T equivalentBeckmannAlpha() const {
        using std::sqrt;
        return sqrt(T(2) / (exponent + T(2)));
    }

    T D(const Vec3<T>& h) const {
        using std::max;
        using std::pow;
        T value = (exponent + T(2)) * T(0.5) * invPi<T>() * pow(max(h.z, T(0)), exponent);
        return select(h.z > T(0), value, T(0));
    }

    T Lambda(const Vec3<T>& w) const {
        return BeckmannDistribution<T>{equivalentBeckmannAlpha()}.Lambda(w);
    }

    T G1(const Vec3<T>& w, const Vec3<T>& h) const { return smithG1(Lambda(w), w, h); }

    // D(h) cosθh = (n+2)/(2π) cos^(n+1)θh is the cosine-power lobe of exponent n + 1.
    Vec3<T> sampleNormal(Vec2<T> u) const { return sampleCosinePowerLobe(u, exponent + T(1)); }
    T normalPdf(const Vec3<T>& h) const { return D(h) * std::max(h.z, T(0)); }
};

}  // namespace shadecheck
