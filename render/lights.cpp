#include "render/lights.h"

#include <cmath>
#include <numbers>

namespace shadecheck::render {
namespace {

// POV-Ray's cubic_spline(low, high, x): 0 below low, 1 above high, (3 − 2p)p² between.
double smoothstep(double low, double high, double x) {
    if (x <= low) return 0.0;
    if (x >= high) return 1.0;
    const double p = (x - low) / (high - low);
    return (3.0 - 2.0 * p) * p * p;
}

}  // namespace

LightSample sampleLight(const Light& light, const Vec3d& point) {
    LightSample s = sampleUnattenuatedLight(light, point);
    double attenuation = 1.0;
    if (light.type == LightType::Spot) {
        const Vec3d axis = normalize(light.pointAt - light.position);
        const double cosAlpha = -dot(s.toLight, axis);
        if (cosAlpha <= 0.0) {
            attenuation = 0.0;
        } else {
            attenuation = std::pow(cosAlpha, light.tightness);
            const double cosRadius = std::cos(light.radius * std::numbers::pi / 180.0);
            const double cosFalloff = std::cos(light.falloff * std::numbers::pi / 180.0);
            if (cosAlpha < cosRadius) attenuation *= smoothstep(cosFalloff, cosRadius, cosAlpha);
        }
    }
    // Fade, with POV-Ray's factor 2: twice as bright at distance 0, 1× at fade_distance.
    if (light.fadePower > 0.0 && std::abs(light.fadeDistance) > 1e-10)
        attenuation *= 2.0 / (1.0 + std::pow(s.distance / light.fadeDistance, light.fadePower));
    s.color = light.color * attenuation;
    return s;
}

}  // namespace shadecheck::render
