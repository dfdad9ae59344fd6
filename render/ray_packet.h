// A hit, and the 16-ray packets the renderer traces together: coherent rays, such as a block of
// pixels or their shadow rays toward one light, share one traversal (or one SIMD pass). Packets
// and their hits are structures of arrays, the layout SIMD code loads without shuffling.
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

// One double per lane, aligned for batch loads of any width up to 512 bits.
using LaneDoubles = std::array<double, kPacketSize>;

struct RayPacket {
    alignas(64) LaneDoubles originX{}, originY{}, originZ{};
    alignas(64) LaneDoubles directionX{}, directionY{}, directionZ{};  // unit
    alignas(64) LaneDoubles tMax{};                                    // occlusion queries only
    std::uint32_t active = 0;  // bit k set: lane k carries a ray (the others hold any values)

    Ray ray(int k) const {
        return {{originX[k], originY[k], originZ[k]}, {directionX[k], directionY[k], directionZ[k]}};
    }
    void set(int k, const Ray& r) {
        originX[k] = r.origin.x, originY[k] = r.origin.y, originZ[k] = r.origin.z;
        directionX[k] = r.direction.x, directionY[k] = r.direction.y, directionZ[k] = r.direction.z;
    }
};

// The nearest hit of each lane of a packet.
struct PacketHits {
    alignas(64) LaneDoubles t, normalX, normalY, normalZ;
    std::array<int, kPacketSize> object;  // −1: no hit (then the other values mean nothing)

    PacketHits() : t{}, normalX{}, normalY{}, normalZ{}, object{} {}
    // Values left unset, for a query that writes every lane at once (the shape list's kernels):
    // zeroing 600 bytes per query was a tenth of Embree's packet path.
    struct Unset {};
    explicit PacketHits(Unset) {}

    bool hit(int k) const { return object[k] >= 0; }
    Hit at(int k) const { return {t[k], object[k], {normalX[k], normalY[k], normalZ[k]}}; }
    std::optional<Hit> get(int k) const { return hit(k) ? std::optional<Hit>(at(k)) : std::nullopt; }
    void set(int k, const Hit& h) {
        t[k] = h.t, object[k] = h.object;
        normalX[k] = h.normal.x, normalY[k] = h.normal.y, normalZ[k] = h.normal.z;
    }
    void clear(int k) { object[k] = -1; }
};

}  // namespace shadecheck::render
