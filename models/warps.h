// Sampling warps from the unit square to directions, each with its solid-angle pdf.
//
// Every warp maps u ∈ [0,1)² to a direction in the local frame (+z up). Warps that can reach the
// horizon (u → 1) may return z = 0 with pdf 0; callers treat pdf 0 as "no sample".
#pragma once

#include <algorithm>
#include <cmath>

#include "models/frame.h"
#include "models/scalar.h"
#include "models/vec.h"

namespace shadecheck {

template <typename T>
Vec3<T> sampleUniformHemisphere(Vec2<T> u) {
    T z = u.x;
    T r = safeSqrt(T(1) - z * z);
    return sphericalDirection(r, z, T(2) * pi<T>() * u.y);
}

template <typename T>
constexpr T uniformHemispherePdf() {
    return T(0.5) * invPi<T>();
}

template <typename T>
Vec3<T> sampleUniformSphere(Vec2<T> u) {
    T z = T(1) - T(2) * u.x;
    T r = safeSqrt(T(1) - z * z);
    return sphericalDirection(r, z, T(2) * pi<T>() * u.y);
}

template <typename T>
constexpr T uniformSpherePdf() {
    return T(0.25) * invPi<T>();
}

// Shirley & Chiu 1997, "A Low Distortion Map Between Disk and Square" (concentric map).
template <typename T>
Vec2<T> sampleConcentricDisk(Vec2<T> u) {
    using std::abs;
    using std::cos;
    using std::sin;
    T ox = T(2) * u.x - T(1);
    T oy = T(2) * u.y - T(1);
    if (ox == T(0) && oy == T(0)) return {T(0), T(0)};
    T r, theta;
    if (abs(ox) > abs(oy)) {
        r = ox;
        theta = pi<T>() / T(4) * (oy / ox);
    } else {
        r = oy;
        theta = pi<T>() / T(2) - pi<T>() / T(4) * (ox / oy);
    }
    return {r * cos(theta), r * sin(theta)};
}

// Malley's method: cosine-weighted hemisphere, pdf = cosθ/π.
template <typename T>
Vec3<T> sampleCosineHemisphere(Vec2<T> u) {
    Vec2<T> d = sampleConcentricDisk(u);
    T z = safeSqrt(T(1) - d.x * d.x - d.y * d.y);
    return {d.x, d.y, z};
}

template <typename T>
constexpr T cosineHemispherePdf(T cosTheta) {
    return std::max(cosTheta, T(0)) * invPi<T>();
}

// Cosine-power lobe about +z: pdf = (n+1)/(2π) cos^n θ over the hemisphere.
// cosθ = (1−u)^(1/(n+1)) = e^t with t = ln(1−u)/(n+1) keeps full precision near the axis for huge
// n; in a narrow format (binary16) cosθ rounds to 1 there, so sinθ is formed from
// sin²θ = −expm1(2t) instead of 1 − cos²θ, and the direction keeps its offset from the axis.
template <typename T>
Vec3<T> sampleCosinePowerLobe(Vec2<T> u, T exponent) {
    using std::exp;
    using std::expm1;
    using std::log1p;
    T t = log1p(-u.x) / (exponent + T(1));
    T cosTheta = exp(t);
    T sinTheta;
    if constexpr (kNarrowFormat<T>) sinTheta = safeSqrt(-expm1(T(2) * t));
    else sinTheta = safeSqrt(T(1) - cosTheta * cosTheta);
    return sphericalDirection(sinTheta, cosTheta, T(2) * pi<T>() * u.y);
}

template <typename T>
T cosinePowerLobePdf(T cosTheta, T exponent) {
    using std::pow;
    if (cosTheta <= T(0)) return T(0);
    return (exponent + T(1)) * T(0.5) * invPi<T>() * pow(cosTheta, exponent);
}

// cos^n θ from sin²θ, as exp((n/2)·ln(1 − sin²θ)): for a narrow format (binary16), in which cos θ
// rounds to 1 near the axis while sin²θ = x² + y² keeps its bits. sin²θ is kept below 1, so n = 0
// gives 1 at the horizon too.
template <typename T>
T cosinePowerFromSine2(T sin2Theta, T exponent) {
    using std::exp;
    using std::log1p;
    using std::min;
    return exp(T(0.5) * exponent * log1p(-min(sin2Theta, belowOneOf<T>())));
}

// The same pdf at a unit direction w; in a narrow format cos^n θ is formed from sin²θ
// (cosinePowerFromSine2).
template <typename T>
T cosinePowerLobePdf(const Vec3<T>& w, T exponent) {
    if constexpr (kNarrowFormat<T>) {
        if (w.z <= T(0)) return T(0);
        return (exponent + T(1)) * T(0.5) * invPi<T>() * cosinePowerFromSine2(w.x * w.x + w.y * w.y, exponent);
    } else {
        return cosinePowerLobePdf(w.z, exponent);
    }
}

}  // namespace shadecheck
