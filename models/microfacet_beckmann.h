// The Beckmann microfacet distribution (Beckmann & Spizzichino 1963; Walter et al. 2007,
// "Microfacet Models for Refraction through Rough Surfaces", EGSR, eqs. 25-27), its exact Smith Λ,
// and sampling of all normals and of visible normals (Heitz & d'Eon 2014, "Importance Sampling
// Microfacet-Based BSDFs using the Distribution of Visible Normals", EGSR; Jakob 2014, "An
// Improved Visible Normal Sampling Routine for the Beckmann Distribution").
//
// α is the rms slope of the microsurface (Walter eq. 25).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>
#include <utility>
#include <vector>

#include "models/frame.h"
#include "models/microfacet_smith.h"
#include "models/parameters.h"
#include "models/scalar.h"
#include "models/vec.h"

namespace shadecheck {

// Solves cdf(x) = target on [lo, hi] for an increasing cdf; `cdfAndDensity(x)` returns the pair
// (cdf(x), cdf'(x)). Newton's method from x, falling back to bisection whenever a step leaves the
// bracket (so it always converges, quadratically once close).
template <typename T, typename CdfAndDensity>
T solveIncreasing(CdfAndDensity&& cdfAndDensity, T target, T lo, T hi, T x) {
    using std::abs;
    using std::max;
    const T tolerance = T(4) * std::numeric_limits<T>::epsilon();
    for (int iteration = 0; iteration < 200; ++iteration) {
        auto [cdf, density] = cdfAndDensity(x);
        T value = cdf - target;
        if (value == T(0)) return x;
        if (value > T(0)) hi = x;
        else lo = x;
        T next = x - value / density;
        if (!(next > lo && next < hi)) next = T(0.5) * (lo + hi);
        if (abs(next - x) <= tolerance * max(T(1), abs(x))) return next;
        x = next;
    }
    return x;
}

// A starting point for Newton on erf(x) = z: Winitzki's approximation of erf⁻¹ (S. Winitzki
// 2008, "A handy approximation for the error function and its inverse"), relative error ~2e-3.
template <typename T>
T erfInverseGuess(T z) {
    using std::log;
    using std::sqrt;
    constexpr T a = T(0.147);
    T l = log(std::max(T(1) - z * z, std::numeric_limits<T>::min()));
    T b = T(2) / (pi<T>() * a) + T(0.5) * l;
    return std::copysign(sqrt(sqrt(b * b - l / a) - b), z);
}

template <typename T>
struct BeckmannDistribution {
    using Scalar = T;
    static constexpr std::string_view kName = "beckmann";
    static constexpr std::string_view kCitation =
        "Beckmann & Spizzichino 1963; Walter et al. 2007, EGSR, eqs. 25-27 (exact Lambda)";
    static constexpr bool kSamplesVisibleNormals = true;

    T alpha = T(0.3);

    static std::vector<ParameterSpec> schema() {
        return {{"alpha", ParameterKind::Scalar, 1e-4, 1.0, Rgb<double>(0.3),
                 "Beckmann roughness alpha (rms slope)"}};
    }
    static BeckmannDistribution fromParameters(const ParameterSet& p) {
        return {convertScalar<T>(p.scalar("alpha"))};
    }

    // Walter eq. 25: D = exp(−tan²θ/α²)/(π α² cos⁴θ), with tan²θ = (x² + y²)/z².
    T D(const Vec3<T>& h) const {
        using std::exp;
        T a2 = alpha * alpha;
        T cos2 = h.z * h.z;
        T tan2 = (h.x * h.x + h.y * h.y) / cos2;
        return select(h.z > T(0), exp(-tan2 / a2) / (pi<T>() * a2 * cos2 * cos2), T(0));
    }

    // The exact Smith Λ of Beckmann (Walter eq. 27 before its rational approximation; Heitz
    // 2014, JCGT 3(2), §5.3): with a = cotθ/α = μ/(α sinθ),
    //     Λ = (erf(a) − 1)/2 + exp(−a²)/(2a√π) = (exp(−a²)/(a√π) − erfc(a))/2.
    // Written with a signed a it is odd-symmetric, so Λ(−w) = −1 − Λ(w) holds for downward w.
    T Lambda(const Vec3<T>& w) const {
        using std::erfc;
        using std::exp;
        using std::sqrt;
        T a = w.z / (alpha * sqrt(w.x * w.x + w.y * w.y));
        return T(0.5) * (exp(-a * a) * std::numbers::inv_sqrtpi_v<T> / a - erfc(a));
    }

    T G1(const Vec3<T>& w, const Vec3<T>& h) const { return smithG1(Lambda(w), w, h); }

    // Normals with density D(h) cosθh: tan²θ = −α² ln(1 − u) (Walter eq. 28), φ = 2πu.
    Vec3<T> sampleNormal(Vec2<T> u) const {
        using std::log1p;
        using std::sqrt;
        T tan2 = -alpha * alpha * log1p(-u.x);
        T cosTheta = T(1) / sqrt(T(1) + tan2);
        T sinTheta = sqrt(tan2) * cosTheta;
        return sphericalDirection(sinTheta, cosTheta, T(2) * pi<T>() * u.y);
    }
    T normalPdf(const Vec3<T>& h) const { return D(h) * std::max(h.z, T(0)); }

    // Visible normals (Heitz & d'Eon 2014, §4; the inversion in Jakob 2014). Stretch wo to the
    // α = 1 configuration; there the slopes (x̃, ỹ) of the facets visible from a direction at
    // angle θ in the xz-plane have density ∝ max(0, 1 − x̃ tanθ) exp(−x̃² − ỹ²)/π, which
    // separates: ỹ is normal with variance 1/2, and x̃ ≤ cotθ has the CDF
    //     C(x) = (erfc(−x) + tanθ/√π·exp(−x²)) / (erfc(−cotθ) + tanθ/√π·exp(−cot²θ)),
    // inverted by safeguarded Newton. Then rotate by the stretched φ and unstretch the slopes.
    // Slopes beyond ±10 have probability below exp(−100) and are not reached.
    Vec3<T> sampleVisibleNormal(const Vec3<T>& wo, Vec2<T> u) const {
        using std::erfc;
        using std::exp;
        using std::log;
        using std::min;
        using std::sqrt;
        Vec3<T> v = normalize(Vec3<T>{alpha * wo.x, alpha * wo.y, wo.z});
        const T invSqrtPi = std::numbers::inv_sqrtpi_v<T>;
        const T limit = T(10);
        T sinThetaV = sinTheta(v);
        T tanTheta = sinThetaV / v.z;
        T cotTheta = v.z / sinThetaV;  // +inf at normal incidence
        T hi = min(cotTheta, limit);
        T normalization = erfc(-hi) + tanTheta * invSqrtPi * exp(-hi * hi);
        auto cdfX = [&](T x) {
            T gauss = exp(-x * x);
            return std::pair{(erfc(-x) + tanTheta * invSqrtPi * gauss) / normalization,
                             T(2) * invSqrtPi * (T(1) - x * tanTheta) * gauss / normalization};
        };
        // Starting points: the normal-incidence solution erf⁻¹(2u − 1) for tanθ < 1; toward
        // grazing the density tends to −x·exp(−x²) on x < cotθ ≈ 0, whose CDF exp(−x²) gives
        // x = −sqrt(−ln u). Either way Newton then needs only a few steps.
        T guessX = tanTheta < T(1) ? erfInverseGuess(T(2) * u.x - T(1)) : -sqrt(-log(std::max(u.x, T(1e-30))));
        guessX = std::clamp(guessX, -limit, hi);
        T slopeX = solveIncreasing(cdfX, u.x, -limit, hi, guessX);
        auto cdfY = [&](T y) { return std::pair{T(0.5) * erfc(-y), invSqrtPi * exp(-y * y)}; };
        T slopeY = solveIncreasing(cdfY, u.y, -limit, limit,
                                   std::clamp(erfInverseGuess(T(2) * u.y - T(1)), -limit, limit));
        T c = cosPhi(v), s = sinPhi(v);
        T sx = alpha * (c * slopeX - s * slopeY);
        T sy = alpha * (s * slopeX + c * slopeY);
        return normalize(Vec3<T>{-sx, -sy, T(1)});
    }
    T visibleNormalPdf(const Vec3<T>& wo, const Vec3<T>& h) const {
        return visibleNormalDensity(*this, wo, h);
    }
};

}  // namespace shadecheck
