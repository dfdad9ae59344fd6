// TriangleHitKernels for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA).
#include "models/simd.h"
#include "render/triangle_hits.h"
#include "render/triangle_refinement.h"

namespace shadecheck::render {
namespace {

using Arch = xsimd::default_arch;
using Batch = xsimd::batch<double, Arch>;
using Mask = xsimd::batch_bool<double, Arch>;
constexpr int kWidth = int(Batch::size);
static_assert(kPacketSize % kWidth == 0);

void refine(const RayPacket& packet, double tMin, const TriangleLanes& in, RefinedHits& out) {
    alignas(64) double smooth[kPacketSize];
    for (int k = 0; k < kPacketSize; ++k) smooth[k] = (in.smooth >> k) & 1u ? 1.0 : 0.0;
    for (int first = 0; first < kPacketSize; first += kWidth) {
        auto lanes = [first](const LaneDoubles& a) { return Batch::load_aligned(a.data() + first); };
        auto vectors = [&](const LaneDoubles& x, const LaneDoubles& y, const LaneDoubles& z) {
            return Vec3<Batch>{lanes(x), lanes(y), lanes(z)};
        };
        const Vec3<Batch> a = vectors(in.ax, in.ay, in.az), b = vectors(in.bx, in.by, in.bz),
                          c = vectors(in.cx, in.cy, in.cz);
        const TriangleRoot<Batch> root = triangleRoot(a, b, c, vectors(packet.originX, packet.originY, packet.originZ),
                                                      vectors(packet.directionX, packet.directionY, packet.directionZ));
        const Mask use = root.hit && root.t >= Batch(tMin);
        const Batch t = xsimd::select(use, root.t, lanes(in.tFloat));
        const Batch u = xsimd::select(use, root.u, lanes(in.uFloat));
        const Batch v = xsimd::select(use, root.v, lanes(in.vFloat));
        const Vec3<Batch> flat = flatNormal(a, b, c);
        const Vec3<Batch> interpolated =
            smoothNormal(vectors(in.n0x, in.n0y, in.n0z), vectors(in.n1x, in.n1y, in.n1z), vectors(in.n2x, in.n2y, in.n2z), u, v);
        const Mask isSmooth = Batch::load_aligned(smooth + first) != Batch(0.0);
        t.store_aligned(out.t.data() + first);
        xsimd::select(isSmooth, interpolated.x, flat.x).store_aligned(out.normalX.data() + first);
        xsimd::select(isSmooth, interpolated.y, flat.y).store_aligned(out.normalY.data() + first);
        xsimd::select(isSmooth, interpolated.z, flat.z).store_aligned(out.normalZ.data() + first);
    }
}

}  // namespace

template <>
const TriangleHitKernels& triangleHitKernels<isaOfArch<Arch>()>() {
    static constexpr TriangleHitKernels kernels{refine};
    return kernels;
}

}  // namespace shadecheck::render
