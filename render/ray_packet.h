// A hit, and the 16-ray packets the renderer traces together: coherent rays, such as a block of
// pixels or their shadow rays toward one light, share one traversal (or one SIMD pass).
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "render/camera.h"

namespace shadecheck::render {

struct Hit {
    double t = 0.0;
    int object = -1;
    Vec3d normal;  // the shape's raw unit normal (not yet flipped toward the ray)
};

// Up to kPacketSize rays traced together (Embree's rtcIntersect16 / rtcOccluded16).
inline constexpr int kPacketSize = 16;
// A packet of primary rays is a square block of pixels this many on a side.
inline constexpr int kPacketSide = 4;
static_assert(kPacketSide * kPacketSide == kPacketSize);

struct RayPacket {
    std::array<Ray, kPacketSize> rays{};
    std::array<double, kPacketSize> tMax{};  // occlusion queries only
    std::uint32_t active = 0;                // bit k set: lane k carries a ray
};

using PacketHits = std::array<std::optional<Hit>, kPacketSize>;

}  // namespace shadecheck::render
