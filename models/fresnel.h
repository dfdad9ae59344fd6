// Fresnel reflectance: exact dielectric, exact conductor (complex n + ik), and Schlick's
// approximation. All take the cosine of the angle between the incident direction and the
// (micro)normal, and return unpolarised reflectance in [0, 1].
#pragma once

#include <algorithm>
#include <cmath>

#include "models/rgb.h"
#include "models/scalar.h"

namespace shadecheck {

// Exact unpolarised dielectric Fresnel for relative IOR eta = n_transmitted / n_incident
// (Born & Wolf, "Principles of Optics", §1.5.2), given eta and its reciprocal (a caller that
// evaluates many cosines for one eta forms 1/eta once). A negative cosine means the ray arrives
// from the inside: the roles of the media swap. Total internal reflection gives 1. Branch-free
// (both sides are computed and one selected), so it compiles for SIMD batches.
template <typename T>
T fresnelDielectric(T cosThetaI, T eta, T inverseEta) {
    cosThetaI = clampTo(cosThetaI, T(-1), T(1));
    Mask<T> inside = cosThetaI < T(0);
    T inverseRatio = select(inside, eta, inverseEta);
    eta = select(inside, inverseEta, eta);
    cosThetaI = select(inside, -cosThetaI, cosThetaI);
    T sin2ThetaT = (T(1) - cosThetaI * cosThetaI) * (inverseRatio * inverseRatio);
    Mask<T> totalInternalReflection = sin2ThetaT >= T(1);
    T cosThetaT = safeSqrt(T(1) - sin2ThetaT);
    // r∥ = a/b and r⊥ = c/d; r∥² + r⊥² over the common denominator (bd)²: one division, and the
    // numerator a sum of squares (no cancellation).
    T a = eta * cosThetaI - cosThetaT;
    T b = eta * cosThetaI + cosThetaT;
    T c = cosThetaI - eta * cosThetaT;
    T d = cosThetaI + eta * cosThetaT;
    T reflectance = T(0.5) * mulAdd(a * d, a * d, sqr(c * b)) / sqr(b * d);
    return select(totalInternalReflection, T(1), reflectance);
}

template <typename T>
T fresnelDielectric(T cosThetaI, T eta) {
    return fresnelDielectric(cosThetaI, eta, T(1) / eta);
}

// Exact unpolarised conductor Fresnel for m = n + ik relative to the outer medium, in the
// real-arithmetic form of Lagarde 2013, "Memo on Fresnel equations" (as pbrt-v3 FrConductor).
// At normal incidence this is ((n−1)² + k²)/((n+1)² + k²).
// Declared inline: GCC otherwise keeps the batch instantiation out of line in the hot loop.
template <typename T>
inline T fresnelConductor(T cosThetaI, T n, T k) {
    T c = clampTo(cosThetaI, T(0), T(1));
    T c2 = c * c;
    T s2 = T(1) - c2;
    T n2 = n * n;
    T k2 = k * k;
    T t0 = n2 - k2 - s2;
    T a2plusb2 = safeSqrt(t0 * t0 + T(4) * n2 * k2);
    T a = safeSqrt(T(0.5) * (a2plusb2 + t0));
    T t1 = a2plusb2 + c2;
    T t2 = T(2) * a * c;
    T t3 = c2 * a2plusb2 + s2 * s2;
    T t4 = t2 * s2;
    // rs = (t1 − t2)/(t1 + t2), rp = rs (t3 − t4)/(t3 + t4), and ½(rs + rp) = rs t3/(t3 + t4):
    // one division.
    return (t1 - t2) * t3 / ((t1 + t2) * (t3 + t4));
}

// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", eq. 15:
// F ≈ F0 + (1 − F0)(1 − cosθ)⁵.
template <typename T>
T fresnelSchlick(T cosThetaI, T f0) {
    T m = T(1) - clampTo(cosThetaI, T(0), T(1));
    T m2 = m * m;
    return f0 + (T(1) - f0) * (m2 * m2 * m);
}

// Schlick's approximation done right for a dielectric seen from either side (relative IOR eta =
// n_transmitted / n_incident, f0 = ((eta − 1)/(eta + 1))², the same from both sides). Fresnel's
// reflectance is unchanged when the media and the angles θi, θt swap (Born & Wolf §1.5.2), so it
// is one function of the angle in the optically thinner medium, the one Schlick's curve fits:
// light inside the denser medium (eta < 1) uses the transmitted cosine, cosθt =
// √(1 − sin²θi/eta²), and total internal reflection (sin²θt ≥ 1) gives 1. The naive form,
// Schlick at cosθi, misses the critical angle entirely.
template <typename T>
T fresnelSchlickDielectric(T cosThetaI, T eta, T f0) {
    const T c = clampTo(cosThetaI, T(0), T(1));
    const T sin2ThetaT = (T(1) - c * c) / (eta * eta);
    const Mask<T> inside = eta < T(1);
    const Mask<T> totalInternalReflection = inside & (sin2ThetaT >= T(1));
    const T cosine = select(inside, safeSqrt(T(1) - select(totalInternalReflection, T(0), sin2ThetaT)), c);
    return select(totalInternalReflection, T(1), fresnelSchlick(cosine, f0));
}

// Reflectance at normal incidence of a dielectric of relative IOR eta: ((eta−1)/(eta+1))², the
// same from either side (Schlick 1994, eq. 15's F0).
template <typename T>
constexpr T dielectricF0(T eta) {
    return (eta - T(1)) * (eta - T(1)) / ((eta + T(1)) * (eta + T(1)));
}

// Reflectance at normal incidence of a conductor: ((n−1)² + k²)/((n+1)² + k²).
template <typename T>
constexpr T conductorF0(T n, T k) {
    return ((n - T(1)) * (n - T(1)) + k * k) / ((n + T(1)) * (n + T(1)) + k * k);
}

template <typename T>
Rgb<T> fresnelConductor(T cosThetaI, const Rgb<T>& n, const Rgb<T>& k) {
    return {fresnelConductor(cosThetaI, n.r, k.r), fresnelConductor(cosThetaI, n.g, k.g),
            fresnelConductor(cosThetaI, n.b, k.b)};
}

template <typename T>
Rgb<T> fresnelSchlick(T cosThetaI, const Rgb<T>& f0) {
    return {fresnelSchlick(cosThetaI, f0.r), fresnelSchlick(cosThetaI, f0.g),
            fresnelSchlick(cosThetaI, f0.b)};
}

}  // namespace shadecheck
