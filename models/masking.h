// Masking-shadowing terms G(wi, wo, h) of microfacet BRDFs: the V-cavity term of Torrance-Sparrow
// and Cook-Torrance, and the two Smith forms (separable and height-correlated) of Heitz 2014,
// "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", JCGT 3(2).
//
// Each is a stateless policy whose G takes the distribution (for its Λ), wi, wo, the
// microfacet normal h and the microfacet cosine cosThetaD = wi·h = wo·h (the caller computes it
// accurately as |wi + wo|/2); all are branch-free. A non-positive cosThetaD means no reflection.
#pragma once

#include <algorithm>
#include <string_view>

#include "models/scalar.h"
#include "models/vec.h"

namespace shadecheck {

// Torrance & Sparrow 1967; Blinn 1977 eq. 5; Cook & Torrance 1982, ACM TOG 1(1), p. 10:
//     G = min(1, 2(n·h)(n·wo)/(wo·h), 2(n·h)(n·wi)/(wi·h)),
// the unmasked fraction of a symmetric V-groove. It ignores the distribution.
struct VCavityMasking {
    static constexpr std::string_view kName = "v-cavity";
    static constexpr std::string_view kCitation = "V-cavity: Cook & Torrance 1982 (Torrance & Sparrow 1967)";

    template <typename Distribution, typename T>
    static T G(const Distribution&, const Vec3<T>& wi, const Vec3<T>& wo, const Vec3<T>& h, T cosThetaD) {
        using std::max;
        using std::min;
        T twoCosThetaH = T(2) * h.z;
        T masking = twoCosThetaH * wo.z / cosThetaD;
        T shadowing = twoCosThetaH * wi.z / cosThetaD;
        return select(cosThetaD > T(0), max(T(0), min(T(1), min(masking, shadowing))), T(0));
    }

    // G/(4 cosθi cosθo), the factor the Cook-Torrance BRDF multiplies D and F by.
    template <typename Distribution, typename T>
    static T visibility(const Distribution& distribution, const Vec3<T>& wi, const Vec3<T>& wo, const Vec3<T>& h,
                        T cosThetaD) {
        return G(distribution, wi, wo, h, cosThetaD) / (T(4) * wi.z * wo.z);
    }
};

// Heitz 2014, eq. 98: masking and shadowing treated as independent, G = G1(wi, h) G1(wo, h),
// for reflection (wi, wo and h all on the upper side, wi·h = wo·h > 0).
struct SmithSeparableMasking {
    static constexpr std::string_view kName = "smith-separable";
    static constexpr std::string_view kCitation = "separable Smith: Heitz 2014, JCGT 3(2), eq. 98";

    template <typename Distribution, typename T>
    static T G(const Distribution& distribution, const Vec3<T>& wi, const Vec3<T>& wo, const Vec3<T>&, T cosThetaD) {
        Mask<T> visible = (cosThetaD > T(0)) & (wi.z > T(0)) & (wo.z > T(0));
        T g = T(1) / ((T(1) + distribution.Lambda(wi)) * (T(1) + distribution.Lambda(wo)));
        return select(visible, g, T(0));
    }

    // G/(4 cosθi cosθo). Where Λ(w) = (r(w) − μ)/(2μ) with r = distribution.smithRoot(w) (GGX:
    // r = √(μ² + α² sin²θ)), 1 + Λ = (r + μ)/(2μ) and the cosines cancel:
    // G/(4 μi μo) = 1/((ri + μi)(ro + μo)), one division instead of four and no cancellation.
    template <typename Distribution, typename T>
    static T visibility(const Distribution& distribution, const Vec3<T>& wi, const Vec3<T>& wo, const Vec3<T>& h,
                        T cosThetaD) {
        if constexpr (requires { distribution.smithRoot(wi); }) {
            Mask<T> visible = (cosThetaD > T(0)) & (wi.z > T(0)) & (wo.z > T(0));
            T product = (distribution.smithRoot(wi) + wi.z) * (distribution.smithRoot(wo) + wo.z);
            return select(visible, T(1) / product, T(0));
        } else {
            return G(distribution, wi, wo, h, cosThetaD) / (T(4) * wi.z * wo.z);
        }
    }
};

// Heitz 2014, eq. 99: height-correlated masking-shadowing,
//     G = χ⁺(wi·h) χ⁺(wo·h) / (1 + Λ(wi) + Λ(wo)), for reflection as above.
struct SmithCorrelatedMasking {
    static constexpr std::string_view kName = "smith-correlated";
    static constexpr std::string_view kCitation = "height-correlated Smith: Heitz 2014, JCGT 3(2), eq. 99";

    template <typename Distribution, typename T>
    static T G(const Distribution& distribution, const Vec3<T>& wi, const Vec3<T>& wo, const Vec3<T>&, T cosThetaD) {
        Mask<T> visible = (cosThetaD > T(0)) & (wi.z > T(0)) & (wo.z > T(0));
        return select(visible, T(1) / (T(1) + distribution.Lambda(wi) + distribution.Lambda(wo)), T(0));
    }

    // G/(4 cosθi cosθo). Where Λ(w) = (r(w) − μ)/(2μ) (see SmithSeparableMasking::visibility),
    // 1 + Λi + Λo = (ri μo + ro μi)/(2 μi μo), so G/(4 μi μo) = ½/(ri μo + ro μi) (eq. 99
    // with GGX's Λ, rewritten): one division instead of four, and a sum of positive terms.
    template <typename Distribution, typename T>
    static T visibility(const Distribution& distribution, const Vec3<T>& wi, const Vec3<T>& wo, const Vec3<T>& h,
                        T cosThetaD) {
        if constexpr (requires { distribution.smithRoot(wi); }) {
            Mask<T> visible = (cosThetaD > T(0)) & (wi.z > T(0)) & (wo.z > T(0));
            // Both products rounded alike (no fused multiply-add): symmetric in wi and wo to the bit.
            T sum = distribution.smithRoot(wi) * wo.z + distribution.smithRoot(wo) * wi.z;
            return select(visible, saturateToFormat(T(0.5) / sum), T(0));
        } else {
            return G(distribution, wi, wo, h, cosThetaD) / (T(4) * wi.z * wo.z);
        }
    }
};

}  // namespace shadecheck
