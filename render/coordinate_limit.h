// The coordinate range a scene may use, inline or in a mesh file.
#pragma once

namespace shadecheck::render {

// Every coordinate and vector component of a scene lies within ±kMaxCoordinate: POV-Ray discards
// intersections farther than its MAX_DISTANCE = 1e7 (shared/reference/povray-3.7-shading.md), so a
// scene reaching beyond it renders differently there by construction, and Embree, which
// intersects in float, still holds positions at 1e7 to one unit. Beyond it (1e300, or a mesh
// vertex at 1e39 that float rounds to infinity) Embree's BVH builder and POV-Ray's parser fail.
inline constexpr double kMaxCoordinate = 1e7;

}  // namespace shadecheck::render
