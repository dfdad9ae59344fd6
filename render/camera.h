// POV-Ray 3.7's camera: the basis built from the scene's modifiers in POV-Ray's fixed order, and
// the primary ray through a pixel centre (povray-3.7-shading.md §1.2-1.3).
#pragma once

#include "render/scene.h"

namespace shadecheck::render {

struct Ray {
    Vec3d origin;
    Vec3d direction;  // unit
};

struct Camera {
    CameraType type = CameraType::Perspective;
    Vec3d location, direction, right, up;
    int width = 1, height = 1;
    double invWidth = 1.0, invHeight = 1.0;  // 1/width, 1/height: set by makeCamera

    // Pixel (column i, row j; row 0 at the top). Inline: it runs once per pixel.
    Ray primaryRay(int i, int j) const {
        // Pixel centres with y flipped: POV-Ray's TracePixel::CreateCameraRay (§1.3).
        const double x = i + 0.5;
        const double y = j - 0.5;
        // Products with the reciprocals: exact for power-of-two sides, within an ulp otherwise.
        const double x0 = x * invWidth - 0.5;
        const double y0 = ((height - 1) - y) * invHeight - 0.5;
        if (type == CameraType::Orthographic) return {location + x0 * right + y0 * up, normalize(direction)};
        const Vec3d d = direction + x0 * right + y0 * up;
        return {location, (1.0 / length(d)) * d};  // normalised with one division, not three
    }
};

Camera makeCamera(const CameraSpec& spec, int width, int height);

}  // namespace shadecheck::render
