// POV-Ray 3.7's ray-depth constants (povray-3.7-shading.md §3-§4), one definition for every
// integrator and tool that casts rays as POV-Ray does.
#pragma once

namespace shadecheck::render {

inline constexpr double kMinIsectDepth = 1e-4;    // every ray's minimum hit distance
inline constexpr double kShadowTolerance = 1e-3;  // the shadow window (1e-3, distance − 1e-3)
inline constexpr double kBackFaceEpsilon = 1e-10; // a light counts where N·L ≥ this

}  // namespace shadecheck::render
