// TriangleHitKernels for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA).
#include "render/packet_batches.h"
#include "render/triangle_hits.h"
#include "render/triangle_refinement.h"

namespace shadecheck::render {
namespace {

void refine(const RayPacket& packet, double tMin, const TriangleLanes& in, RefinedHits& out) {
    alignas(64) LaneDoubles smooth;
    for (int k = 0; k < kPacketSize; ++k) smooth[k] = (in.smooth >> k) & 1u ? 1.0 : 0.0;
    for (int chunk = 0; chunk < kChunks; ++chunk) {
        const Vec3<Batch> a = load(in.ax, in.ay, in.az, chunk), b = load(in.bx, in.by, in.bz, chunk),
                          c = load(in.cx, in.cy, in.cz, chunk);
        const TriangleRoot<Batch> root = triangleRoot(a, b, c, origins(packet, chunk), directions(packet, chunk));
        const Mask use = root.hit && root.t >= Batch(tMin);
        const Batch t = xsimd::select(use, root.t, load(in.tFloat, chunk));
        const Batch u = xsimd::select(use, root.u, load(in.uFloat, chunk));
        const Batch v = xsimd::select(use, root.v, load(in.vFloat, chunk));
        const Vec3<Batch> flat = flatNormal(a, b, c);
        const Vec3<Batch> interpolated =
            smoothNormal(load(in.n0x, in.n0y, in.n0z, chunk), load(in.n1x, in.n1y, in.n1z, chunk),
                         load(in.n2x, in.n2y, in.n2z, chunk), u, v);
        const Mask isSmooth = load(smooth, chunk) != Batch(0.0);
        store(t, out.t, chunk);
        store({xsimd::select(isSmooth, interpolated.x, flat.x), xsimd::select(isSmooth, interpolated.y, flat.y),
               xsimd::select(isSmooth, interpolated.z, flat.z)},
              out.normalX, out.normalY, out.normalZ, chunk);
    }
}

}  // namespace

template <>
const TriangleHitKernels& triangleHitKernels<kKernelIsa>() {
    static constexpr TriangleHitKernels kernels{refine};
    return kernels;
}

}  // namespace shadecheck::render
