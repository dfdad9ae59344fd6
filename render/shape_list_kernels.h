// The packet queries of a ShapeList as each per-ISA build of render/shape_list_kernels.cpp defines
// them; the table names no SIMD type, so ShapeList (built for the baseline ISA) reaches every
// ISA's kernels through plain function pointers and calls only one the CPU has. Internal.
#pragma once

#include <cstdint>

#include "models/isa.h"
#include "render/ray_packet.h"

namespace shadecheck::render {

class ShapeList;

struct ShapeListKernels {
    void (*intersect)(const ShapeList& list, const RayPacket& packet, double tMin, PacketHits& hits);
    std::uint32_t (*occluded)(const ShapeList& list, const RayPacket& packet, double tMin);
};

// Defined by the translation unit built for `isa` (sse2, sse4.2, avx2, avx512).
template <Isa isa>
const ShapeListKernels& shapeListKernels();

}  // namespace shadecheck::render
