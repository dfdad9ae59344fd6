// The GGX / Trowbridge-Reitz microfacet distribution (Trowbridge & Reitz 1975, JOSA 65(5); Walter
// et al. 2007, "Microfacet Models for Refraction through Rough Surfaces", EGSR, eqs. 33-34), its
// Smith Λ, and sampling of all normals and of visible normals (Heitz 2018, JCGT 7(4)).
//
// α is the distribution's roughness: the rms slope is infinite for GGX, but α² is the variance
// scale of the slope distribution and D(n) = 1/(πα²).
#pragma once

#include <cmath>
#include <string_view>
#include <vector>

#include "models/frame.h"
#include "models/microfacet_smith.h"
#include "models/parameters.h"
#include "models/scalar.h"
#include "models/vec.h"

namespace shadecheck {

template <typename T>
struct GgxDistribution {
    using Scalar = T;
    static constexpr std::string_view kName = "ggx";
    static constexpr std::string_view kCitation =
        "GGX/Trowbridge-Reitz: Walter et al. 2007, EGSR, eqs. 33-34";
    static constexpr bool kSamplesVisibleNormals = true;

    T alpha = T(0.3);

    static std::vector<ParameterSpec> schema() {
        return {{"alpha", ParameterKind::Scalar, 1e-4, 1.0, Rgb<double>(0.3),
                 "GGX roughness alpha (D(n) = 1/(pi alpha^2))"}};
    }
    // α at least √(smallest normal) of T, so that α² is a normal number: 2⁻⁷ in binary16
    // (Filament's mediump limit, 0.089² ≈ 2⁻⁷, for the same reason), far below 1e-4 in float.
    static GgxDistribution fromParameters(const ParameterSet& p) {
        using std::max;
        using std::sqrt;
        const T smallest = sqrt(T(std::numeric_limits<LaneType<T>>::min()));
        return {max(convertScalar<T>(p.scalar("alpha")), smallest)};
    }

    // Walter eq. 33: D = α²/(π cos⁴θ (α² + tan²θ)²) = α²/(π (sin²θ + α² cos²θ)²) for a unit h,
    // written with x² + y² for sin²θ so that no 1 − cos² cancels near the normal, and as (α/s)²/π
    // so that s² (α⁴ at the peak) never underflows (Filament's D_GGX does the same).
    T D(const Vec3<T>& h) const {
        T a2 = alpha * alpha;
        T s = h.x * h.x + h.y * h.y + a2 * h.z * h.z;
        T k = alpha / s;
        return select(h.z > T(0), saturateToFormat(k * k * invPi<T>()), T(0));
    }

    // Walter eq. 34 as Λ (Heitz 2014, JCGT 3(2), §5.3): Λ = (−1 + sqrt(1 + α² tan²θ))/2. For a
    // downward w the analytic continuation (√(μ² + α² sin²θ) − μ)/(2μ) keeps Λ(−w) = −1 − Λ(w).
    // For μ > 0 the numerator is rewritten as α² sin²θ/(√(...) + μ) to avoid cancellation.
    // Both cases share one division (the second factor of the upward denominator becomes 1).
    T Lambda(const Vec3<T>& w) const {
        T mu = w.z;
        T a2s2 = alpha * alpha * (w.x * w.x + w.y * w.y);
        T root = smithRoot(w);
        Mask<T> up = mu > T(0);
        return select(up, a2s2, root - mu) / (T(2) * mu * select(up, root + mu, T(1)));
    }

    // r = √(μ² + α² sin²θ) = |μ| √(1 + α² tan²θ), so that Λ = (r − μ)/(2μ): the masking
    // policies combine it with the cosines (masking.h).
    T smithRoot(const Vec3<T>& w) const {
        using std::sqrt;
        return sqrt(w.z * w.z + alpha * alpha * (w.x * w.x + w.y * w.y));
    }

    T G1(const Vec3<T>& w, const Vec3<T>& h) const { return smithG1(Lambda(w), w, h); }

    // Normals with density D(h) cosθh: tan²θ = α² u/(1 − u) (Walter eq. 35), φ = 2πu.
    Vec3<T> sampleNormal(Vec2<T> u) const {
        using std::sqrt;
        T a2 = alpha * alpha;
        T denominator = T(1) - u.x * (T(1) - a2);
        T cosTheta = sqrt((T(1) - u.x) / denominator);
        T sinTheta = sqrt(a2 * u.x / denominator);
        return sphericalDirection(sinTheta, cosTheta, T(2) * pi<T>() * u.y);
    }
    T normalPdf(const Vec3<T>& h) const { return D(h) * std::max(h.z, T(0)); }

    // Heitz 2018, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), §4 and App. A:
    // stretch wo to the α = 1 configuration, sample the projected hemisphere of the unit sphere
    // seen from it (a disk, with its far half squeezed by (1 + cosθ)/2), unstretch.
    Vec3<T> sampleVisibleNormal(const Vec3<T>& wo, Vec2<T> u) const {
        using std::cos;
        using std::max;
        using std::sin;
        using std::sqrt;
        Vec3<T> v = normalize(Vec3<T>{alpha * wo.x, alpha * wo.y, wo.z});
        T lengthSquared = v.x * v.x + v.y * v.y;
        Vec3<T> t1 = lengthSquared > T(0) ? Vec3<T>{-v.y, v.x, T(0)} / sqrt(lengthSquared)
                                          : Vec3<T>{T(1), T(0), T(0)};
        Vec3<T> t2 = cross(v, t1);
        T r = sqrt(u.x);
        T phi = T(2) * pi<T>() * u.y;
        T p1 = r * cos(phi);
        T p2 = r * sin(phi);
        T s = T(0.5) * (T(1) + v.z);
        p2 = (T(1) - s) * safeSqrt(T(1) - p1 * p1) + s * p2;
        Vec3<T> nh = p1 * t1 + p2 * t2 + safeSqrt(T(1) - p1 * p1 - p2 * p2) * v;
        return normalize(Vec3<T>{alpha * nh.x, alpha * nh.y, max(nh.z, T(0))});
    }
    T visibleNormalPdf(const Vec3<T>& wo, const Vec3<T>& h) const {
        return visibleNormalDensity(*this, wo, h);
    }
};

}  // namespace shadecheck
