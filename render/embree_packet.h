// Embree's 16-wide float packets made from RayTracer's double ones: how RayTracer queries Embree,
// and how a benchmark times Embree alone on the same rays (bench/tool/trace_limit.h). Plain loops
// over the lanes, built once per ISA (embree_lanes.h), where the compiler vectorises most of them
// to that ISA's width.
#pragma once

#include <embree3/rtcore.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "render/ray_packet.h"

namespace shadecheck::render {

// Embree geometry masks: what a primary ray sees, and what casts shadows.
inline constexpr unsigned kMaskVisible = 1u;
inline constexpr unsigned kMaskShadow = 2u;

// A double window end as a float one: +∞ from about the float range up.
inline float farFloat(double tMax) { return tMax >= 3.0e38 ? INFINITY : float(tMax); }

// The far end of a float ray when the nearest plane hit is at tPlane (> 0): one float step
// beyond, so no bounded hit that may be nearer in double is cut off; the nearer of the two wins
// afterwards. The next float up of a positive finite float is its bit pattern plus one (inline,
// unlike std::nextafter, which is a libm call per ray).
inline float farEnd(double tPlane) {
    if (!(tPlane < 3.0e38)) return INFINITY;
    return std::bit_cast<float>(std::bit_cast<std::uint32_t>(float(tPlane)) + 1u);
}

// Embree's float packet (RTCRay16, or the ray of an RTCRayHit16) from the double one, each lane
// converted as one ray is, with id k in lane k and the window [tMin, tFar[k]]. Lanes not in
// `active` are off whichever way Embree reads them: valid 0 and, for the ray-stream path (which
// ignores the valid array and takes a lane as active when tnear ≤ tfar), tnear > tfar, with a
// harmless ray; whatever data the caller left in such a lane never reaches Embree. Plain loops
// over the arrays, which the compiler vectorises.
template <typename FloatPacket>
void setEmbreeLanes(FloatPacket& r, int* valid, const RayPacket& packet, std::uint32_t active, double tMin,
                    const float* tFar, unsigned mask) {
    for (int k = 0; k < kPacketSize; ++k) {
        r.org_x[k] = float(packet.originX[k]);
        r.org_y[k] = float(packet.originY[k]);
        r.org_z[k] = float(packet.originZ[k]);
        r.dir_x[k] = float(packet.directionX[k]);
        r.dir_y[k] = float(packet.directionY[k]);
        r.dir_z[k] = float(packet.directionZ[k]);
        r.tnear[k] = float(tMin);
        r.tfar[k] = tFar[k];
        r.mask[k] = mask;
        r.time[k] = 0.0f;
        r.flags[k] = 0;
        r.id[k] = unsigned(k);
        valid[k] = -1;
    }
    for (std::uint32_t off = ~active & ((1u << kPacketSize) - 1u); off; off &= off - 1) {
        const int k = std::countr_zero(off);
        valid[k] = 0;
        r.org_x[k] = r.org_y[k] = r.org_z[k] = 0.0f;
        r.dir_x[k] = r.dir_y[k] = 0.0f;
        r.dir_z[k] = 1.0f;
        r.tnear[k] = 1.0f;
        r.tfar[k] = -INFINITY;
    }
}

// A primary query of `packet` (its active lanes) beyond `planes`, each lane's nearest plane hit:
// Embree's lanes as setEmbreeLanes with each far end one float step beyond the lane's plane hit
// (farEnd; +∞ without one), `tMax` the same far ends in double (user geometry accepts only roots
// nearer), and the hits cleared.
inline void setPrimaryLanes(RTCRayHit16& rayhit, int* valid, const RayPacket& packet, double tMin,
                            const PacketHits& planes, LaneDoubles& tMax) {
    alignas(64) float tFar[kPacketSize];
    for (int k = 0; k < kPacketSize; ++k) {
        tMax[k] = planes.hit(k) ? planes.t[k] : INFINITY;
        tFar[k] = farEnd(tMax[k]);
    }
    setEmbreeLanes(rayhit.ray, valid, packet, packet.active, tMin, tFar, kMaskVisible);
    for (int k = 0; k < kPacketSize; ++k) {
        rayhit.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rayhit.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
}

// A shadow query of the lanes in `lanes` whose window (tMin, packet.tMax) is not empty, which it
// returns; far ends farFloat(packet.tMax).
inline std::uint32_t setShadowLanes(RTCRay16& rays, int* valid, const RayPacket& packet, std::uint32_t lanes,
                                    double tMin) {
    alignas(64) float tFar[kPacketSize];
    std::uint32_t open = 0;
    for (int k = 0; k < kPacketSize; ++k) {
        open |= std::uint32_t(packet.tMax[k] > tMin) << k;
        tFar[k] = farFloat(packet.tMax[k]);
    }
    lanes &= open;
    setEmbreeLanes(rays, valid, packet, lanes, tMin, tFar, kMaskShadow);
    return lanes;
}

// The lanes of a shadow query that Embree found blocked (it sets their far end to -∞).
inline std::uint32_t blockedLanes(const RTCRay16& rays, const int* valid) {
    std::uint32_t blocked = 0;
    for (int k = 0; k < kPacketSize; ++k) blocked |= std::uint32_t(valid[k] != 0 && rays.tfar[k] == -INFINITY) << k;
    return blocked;
}

}  // namespace shadecheck::render
