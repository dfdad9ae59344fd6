// Embree's float packets set up from RayTracer's double ones (render/embree_packet.h) on the
// selected ISA, where the lane loops vectorise to that ISA's width. Built once per ISA
// (render/embree_lane_kernels.cpp); the table names no SIMD type.
#pragma once

#include <embree3/rtcore.h>

#include <cstdint>

#include "models/isa.h"
#include "render/embree_packet.h"
#include "render/ray_packet.h"

namespace shadecheck::render {

struct EmbreeLaneKernels {
    // setPrimaryLanes, setShadowLanes and blockedLanes of embree_packet.h.
    std::uint32_t (*primary)(RTCRayHit16& rayhit, int* valid, const RayPacket& packet, double tMin,
                             const PacketHits& planes, LaneDoubles& tMax, const SceneBox* box);
    std::uint32_t (*shadow)(RTCRay16& rays, int* valid, const RayPacket& packet, std::uint32_t lanes, double tMin,
                            const SceneBox* box);
    std::uint32_t (*blocked)(const RTCRay16& rays, const int* valid);
};

// Defined by the translation unit built for `isa` (sse2, sse4.2, avx2, avx512).
template <Isa isa>
const EmbreeLaneKernels& embreeLaneKernels();

// The kernels `isa` runs (kernelIsa).
const EmbreeLaneKernels& embreeLaneKernelsFor(Isa isa);

}  // namespace shadecheck::render
