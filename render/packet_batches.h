// The double batches of the instruction set a renderer kernel translation unit is built for
// (shadecheck_add_isa_kernels), and a packet's lane arrays seen as chunks of them. Include only in
// those units: everything here has internal linkage, one copy in each ISA's object.
#pragma once

#include "models/simd.h"
#include "render/ray_packet.h"

namespace shadecheck::render {
namespace {

using Arch = xsimd::default_arch;
using Batch = xsimd::batch<double, Arch>;
using Mask = xsimd::batch_bool<double, Arch>;
constexpr int kWidth = int(Batch::size);       // lanes per batch: 8, 4 or 2
constexpr int kChunks = kPacketSize / kWidth;  // batches per packet
static_assert(kPacketSize % kWidth == 0);
constexpr Isa kKernelIsa = isaOfArch<Arch>();

inline Vec3<Batch> broadcast(const Vec3d& v) { return {Batch(v.x), Batch(v.y), Batch(v.z)}; }
inline Rgb<Batch> broadcast(const Rgbd& c) { return {Batch(c.r), Batch(c.g), Batch(c.b)}; }

// Chunk `chunk` (lanes chunk·kWidth onward) of per-lane arrays.
inline Batch load(const LaneDoubles& lanes, int chunk) { return Batch::load_aligned(lanes.data() + chunk * kWidth); }
inline Vec3<Batch> load(const LaneDoubles& x, const LaneDoubles& y, const LaneDoubles& z, int chunk) {
    return {load(x, chunk), load(y, chunk), load(z, chunk)};
}
inline void store(const Batch& a, LaneDoubles& lanes, int chunk) { a.store_aligned(lanes.data() + chunk * kWidth); }
inline void store(const Vec3<Batch>& a, LaneDoubles& x, LaneDoubles& y, LaneDoubles& z, int chunk) {
    store(a.x, x, chunk), store(a.y, y, chunk), store(a.z, z, chunk);
}

inline Vec3<Batch> origins(const RayPacket& p, int chunk) { return load(p.originX, p.originY, p.originZ, chunk); }
inline Vec3<Batch> directions(const RayPacket& p, int chunk) {
    return load(p.directionX, p.directionY, p.directionZ, chunk);
}

}  // namespace
}  // namespace shadecheck::render
