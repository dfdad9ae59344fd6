// A light seen from a surface point: direction, distance and attenuated colour, as POV-Ray's
// Trace::ComputeOneWhiteLightRay and Attenuate_Light compute them (povray-3.7-shading.md §3).
#pragma once

#include "render/scene.h"

namespace shadecheck::render {

struct LightSample {
    Vec3d toLight;    // unit
    double distance;  // parallel lights: the projected distance to the plane through the light
    Rgbd color;       // after spot and fade attenuation
};

LightSample sampleLight(const Light& light, const Vec3d& point);

// The same for a light with no spot cone and no fade (the colour as given). Inline: it runs per
// light per shaded point.
inline LightSample sampleUnattenuatedLight(const Light& light, const Vec3d& point) {
    LightSample s;
    if (light.type == LightType::Parallel) {
        const Vec3d axis = normalize(light.pointAt - light.position);
        s.toLight = -axis;
        s.distance = -dot(axis, light.position - point);
    } else {
        const Vec3d v = light.position - point;
        s.distance = length(v);
        s.toLight = (1.0 / s.distance) * v;  // one division, not three
    }
    s.color = light.color;
    return s;
}

}  // namespace shadecheck::render
