// EmbreeLaneKernels for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA).
#include "render/embree_lanes.h"
#include "render/embree_packet.h"
#include "render/packet_batches.h"

namespace shadecheck::render {

template <>
const EmbreeLaneKernels& embreeLaneKernels<kKernelIsa>() {
    static constexpr EmbreeLaneKernels kernels{setPrimaryLanes, setShadowLanes, blockedLanes};
    return kernels;
}

}  // namespace shadecheck::render
