// The primary rays of a block of kPacketSide × kPacketSide pixels at once: Camera::primaryRay's
// arithmetic on the selected ISA's double batches, so each lane is that pixel's ray to the bit.
// Built once per ISA (render/primary_ray_kernels.cpp); this table names no SIMD type.
#pragma once

#include "models/isa.h"
#include "render/camera.h"
#include "render/ray_packet.h"

namespace shadecheck::render {

struct PrimaryRayKernels {
    // Lane k = (dx, dy) with k = dy·kPacketSide + dx gets camera.primaryRay(x0 + dx, y0 + dy), for
    // every lane (pixels beyond the image too); packet.active is left as it is.
    void (*block)(const Camera& camera, int x0, int y0, RayPacket& packet);
};

// Defined by the translation unit built for `isa` (sse2, sse4.2, avx2, avx512).
template <Isa isa>
const PrimaryRayKernels& primaryRayKernels();

// The kernels `isa` runs (kernelIsa).
const PrimaryRayKernels& primaryRayKernelsFor(Isa isa);

}  // namespace shadecheck::render
