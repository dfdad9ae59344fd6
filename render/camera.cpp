#include "render/camera.h"

#include <cmath>
#include <numbers>

#include "render/primary_rays.h"

namespace shadecheck::render {

Camera makeCamera(const CameraSpec& spec, int width, int height) {
    Camera c;
    c.type = spec.type;
    c.width = width;
    c.height = height;
    c.invWidth = 1.0 / width;
    c.invHeight = 1.0 / height;
    c.location = spec.location;
    c.right = spec.right;
    c.up = spec.up;
    c.direction = spec.direction.value_or(Vec3d{0, 0, 1});
    const Vec3d sky = spec.sky.value_or(Vec3d{0, 1, 0});
    // Applied in POV-Ray's order: right, direction, angle, up, sky, location, look_at (§1.2).
    if (spec.angle) {
        c.direction = normalize(c.direction) *
                      (length(c.right) / (2.0 * std::tan(*spec.angle * std::numbers::pi / 360.0)));
    }
    if (spec.lookAt) {
        const double lengthD = length(c.direction), lengthU = length(c.up), lengthR = length(c.right);
        const double handedness = dot(cross(c.up, c.direction), c.right);
        const Vec3d d = normalize(*spec.lookAt - c.location);
        const Vec3d skyCrossD = cross(sky, d);
        Vec3d r = normalize(c.right);
        if (std::abs(skyCrossD.x) >= 1e-10 || std::abs(skyCrossD.y) >= 1e-10 || std::abs(skyCrossD.z) >= 1e-10)
            r = normalize(skyCrossD);
        const Vec3d u = cross(d, r);
        c.direction = d * lengthD;
        c.right = r * (handedness > 0 ? lengthR : -lengthR);
        c.up = u * lengthU;
    }
    // Orthographic window: the scene format always gives right and up, so POV-Ray rescales only
    // when an angle is given (§1.2 step 3).
    if (c.type == CameraType::Orthographic && spec.angle) {
        const double k1 = length(spec.lookAt.value_or(Vec3d{0, 0, 1}) - c.location);
        const double k2 = length(c.direction);
        c.right = c.right * (k1 / k2);
        c.up = c.up * (k1 / k2);
    }
    return c;
}

const PrimaryRayKernels& primaryRayKernelsFor(Isa isa) {
    return withKernelIsa(isa,
                         [](auto kernel) -> const PrimaryRayKernels& { return primaryRayKernels<kernel.value>(); });
}

}  // namespace shadecheck::render
