// The mesh hits of a packet refined in double precision at once (render/triangle_refinement.h
// on the selected ISA's double batches), each lane to the bit as RayTracer's single-ray query
// refines it. Built once per ISA (render/triangle_hit_kernels.cpp); the table names no SIMD type.
#pragma once

#include <cstdint>

#include "models/isa.h"
#include "render/ray_packet.h"

namespace shadecheck::render {

// Each lane's triangle and Embree's float answer for it, gathered by the caller (lanes not
// refined hold any finite values).
struct TriangleLanes {
    alignas(64) LaneDoubles ax, ay, az, bx, by, bz, cx, cy, cz;           // the stored float vertices
    alignas(64) LaneDoubles n0x, n0y, n0z, n1x, n1y, n1z, n2x, n2y, n2z;  // unit vertex normals
    alignas(64) LaneDoubles tFloat, uFloat, vFloat;  // Embree's hit, kept where the double root fails
    std::uint32_t smooth = 0;                        // lanes whose normal is interpolated (else the flat normal)
};

struct RefinedHits {
    alignas(64) LaneDoubles t, normalX, normalY, normalZ;
};

struct TriangleHitKernels {
    // For every lane: the double root where it is a hit at t ≥ tMin, else Embree's float one,
    // and the normal at it.
    void (*refine)(const RayPacket& packet, double tMin, const TriangleLanes& lanes, RefinedHits& out);
};

// Defined by the translation unit built for `isa` (sse2, sse4.2, avx2, avx512).
template <Isa isa>
const TriangleHitKernels& triangleHitKernels();

// The kernels `isa` runs (kernelIsa).
const TriangleHitKernels& triangleHitKernelsFor(Isa isa);

}  // namespace shadecheck::render
