// Embree's 16-wide float packets made from RayTracer's double ones: how RayTracer queries Embree,
// and how a benchmark times Embree alone on the same rays (bench/tool/trace_limit.h). Plain loops
// over the lanes, built once per ISA (embree_lanes.h), where the compiler vectorises most of them
// to that ISA's width.
#pragma once

#include <embree3/rtcore.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>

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

// The box around everything in an Embree scene (rtcGetSceneBounds): a ray that misses it cannot
// hit anything there, so it needs no query (POV-Ray too bounds its objects before testing them).
struct SceneBox {
    float lower[3], upper[3];
    float scale;  // the largest magnitude of a corner coordinate
};

// The box around everything in Embree's `scene` (committed); none where it is empty or unbounded.
inline std::optional<SceneBox> sceneBox(RTCScene scene) {
    RTCBounds bounds;
    rtcGetSceneBounds(scene, &bounds);
    const SceneBox box{{bounds.lower_x, bounds.lower_y, bounds.lower_z},
                       {bounds.upper_x, bounds.upper_y, bounds.upper_z},
                       std::max({std::fabs(bounds.lower_x), std::fabs(bounds.lower_y), std::fabs(bounds.lower_z),
                                 std::fabs(bounds.upper_x), std::fabs(bounds.upper_y), std::fabs(bounds.upper_z)})};
    for (int a = 0; a < 3; ++a)
        if (!(box.lower[a] <= box.upper[a]) || !std::isfinite(box.lower[a]) || !std::isfinite(box.upper[a]))
            return std::nullopt;
    return box;
}

// The lanes among `lanes` whose ray in `packet`, rounded to float as Embree will trace it over
// [0, tFar], may meet `box`: a slab test against the box grown by 1e-5 of (scale + the origin's
// largest magnitude).
// The test's own float rounding is below 5ε (|box| + |origin|) in space (ε = 2⁻²⁴), and Embree's
// hits lie within a few ε |box| of their triangles, so the growth keeps a margin of about 30 and
// no lane that Embree could find a hit for is dropped. A ray along a face plane of the grown box
// (0 × ∞ in its slab) is dropped: it stays the whole growth away from the box.
inline std::uint32_t lanesMeetingBox(const RayPacket& packet, const float* tFar, std::uint32_t lanes,
                                     const SceneBox& box) {
    constexpr float kGrowth = 1.0e-5f;
    std::uint32_t meet = 0;
    for (int k = 0; k < kPacketSize; ++k) {
        const float ox = float(packet.originX[k]), oy = float(packet.originY[k]), oz = float(packet.originZ[k]);
        const float pad = kGrowth * (box.scale + std::max(std::max(std::fabs(ox), std::fabs(oy)), std::fabs(oz)));
        const float ix = 1.0f / float(packet.directionX[k]), iy = 1.0f / float(packet.directionY[k]),
                    iz = 1.0f / float(packet.directionZ[k]);
        const float ax = (box.lower[0] - pad - ox) * ix, bx = (box.upper[0] + pad - ox) * ix;
        const float ay = (box.lower[1] - pad - oy) * iy, by = (box.upper[1] + pad - oy) * iy;
        const float az = (box.lower[2] - pad - oz) * iz, bz = (box.upper[2] + pad - oz) * iz;
        const float tIn = std::max(std::max(std::min(ax, bx), std::min(ay, by)), std::max(std::min(az, bz), 0.0f));
        const float tOut = std::min(std::min(std::max(ax, bx), std::max(ay, by)),
                                    std::min(std::max(az, bz), tFar[k] * (1.0f + kGrowth)));
        meet |= std::uint32_t(tIn <= tOut) << k;
    }
    return lanes & meet;
}

// Embree's float packet (RTCRay16, or the ray of an RTCRayHit16) from the double one, each lane
// converted as one ray is, with id k in lane k and the window [tMin, tFar[k]]; the lanes it
// leaves on, which are those of `active` whose ray meets `box` where one is given. The lanes left
// off are off whichever way Embree reads them: valid 0 and, for the ray-stream path (which
// ignores the valid array and takes a lane as active when tnear ≤ tfar), tnear > tfar, with a
// harmless ray; whatever data the caller left in such a lane never reaches Embree. Where no lane
// is left on, nothing is written: the packet is not to be queried (the box test comes first, as
// most packets of a scene with open space around its objects miss the box). Plain loops over the
// arrays, which the compiler vectorises.
template <typename FloatPacket>
std::uint32_t setEmbreeLanes(FloatPacket& r, int* valid, const RayPacket& packet, std::uint32_t active, double tMin,
                             const float* tFar, unsigned mask, const SceneBox* box) {
    if (box) active = lanesMeetingBox(packet, tFar, active, *box);
    if (!active) return 0;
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
    }
    for (int k = 0; k < kPacketSize; ++k) valid[k] = (active >> k) & 1u ? -1 : 0;
    for (std::uint32_t off = ~active & ((1u << kPacketSize) - 1u); off; off &= off - 1) {
        const int k = std::countr_zero(off);
        r.org_x[k] = r.org_y[k] = r.org_z[k] = 0.0f;
        r.dir_x[k] = r.dir_y[k] = 0.0f;
        r.dir_z[k] = 1.0f;
        r.tnear[k] = 1.0f;
        r.tfar[k] = -INFINITY;
    }
    return active;
}

// A primary query of `packet` (its active lanes) beyond `planes`, each lane's nearest plane hit:
// Embree's lanes as setEmbreeLanes with each far end one float step beyond the lane's plane hit
// (farEnd; +∞ without one), `tMax` the same far ends in double (user geometry accepts only roots
// nearer), and the hits cleared; the lanes it leaves on (setEmbreeLanes), none where the query is
// not to be made.
inline std::uint32_t setPrimaryLanes(RTCRayHit16& rayhit, int* valid, const RayPacket& packet, double tMin,
                                     const PacketHits& planes, LaneDoubles& tMax, const SceneBox* box) {
    alignas(64) float tFar[kPacketSize];
    for (int k = 0; k < kPacketSize; ++k) {
        tMax[k] = planes.hit(k) ? planes.t[k] : INFINITY;
        tFar[k] = farEnd(tMax[k]);
    }
    const std::uint32_t on = setEmbreeLanes(rayhit.ray, valid, packet, packet.active, tMin, tFar, kMaskVisible, box);
    if (!on) return 0;
    for (int k = 0; k < kPacketSize; ++k) {
        rayhit.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        rayhit.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    return on;
}

// A shadow query of the lanes in `lanes` whose window (tMin, packet.tMax) is not empty, with far
// ends farFloat(packet.tMax); the lanes it leaves on (setEmbreeLanes), none where the query is not
// to be made.
inline std::uint32_t setShadowLanes(RTCRay16& rays, int* valid, const RayPacket& packet, std::uint32_t lanes,
                                    double tMin, const SceneBox* box) {
    alignas(64) float tFar[kPacketSize];
    std::uint32_t open = 0;
    for (int k = 0; k < kPacketSize; ++k) {
        open |= std::uint32_t(packet.tMax[k] > tMin) << k;
        tFar[k] = farFloat(packet.tMax[k]);
    }
    return setEmbreeLanes(rays, valid, packet, lanes & open, tMin, tFar, kMaskShadow, box);
}

// The lanes of a shadow query that Embree found blocked (it sets their far end to -∞).
inline std::uint32_t blockedLanes(const RTCRay16& rays, const int* valid) {
    std::uint32_t blocked = 0;
    for (int k = 0; k < kPacketSize; ++k) blocked |= std::uint32_t(valid[k] != 0 && rays.tfar[k] == -INFINITY) << k;
    return blocked;
}

}  // namespace shadecheck::render
