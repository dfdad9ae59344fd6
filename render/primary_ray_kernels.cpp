// PrimaryRayKernels for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA): Camera::primaryRay, operation for operation.
#include "models/simd.h"
#include "render/primary_rays.h"

namespace shadecheck::render {
namespace {

using Arch = xsimd::default_arch;
using Batch = xsimd::batch<double, Arch>;
constexpr int kWidth = int(Batch::size);
static_assert(kPacketSize % kWidth == 0);

// Each lane's pixel offset within the block.
struct LaneOffsets {
    alignas(64) LaneDoubles dx, dy;
    LaneOffsets() {
        for (int k = 0; k < kPacketSize; ++k) dx[k] = double(k % kPacketSide), dy[k] = double(k / kPacketSide);
    }
};
const LaneOffsets kOffsets;

Vec3<Batch> broadcast(const Vec3d& v) { return {Batch(v.x), Batch(v.y), Batch(v.z)}; }

void store(const Vec3<Batch>& a, LaneDoubles& x, LaneDoubles& y, LaneDoubles& z, int first) {
    a.x.store_aligned(x.data() + first);
    a.y.store_aligned(y.data() + first);
    a.z.store_aligned(z.data() + first);
}

void block(const Camera& camera, int x0, int y0, RayPacket& packet) {
    const Vec3<Batch> right = broadcast(camera.right), up = broadcast(camera.up);
    for (int first = 0; first < kPacketSize; first += kWidth) {
        // i + 0.5 and j − 0.5 are exact in double for any pixel index, as in primaryRay.
        const Batch i = Batch(double(x0)) + Batch::load_aligned(kOffsets.dx.data() + first);
        const Batch j = Batch(double(y0)) + Batch::load_aligned(kOffsets.dy.data() + first);
        const Batch x = i + Batch(0.5);
        const Batch y = j - Batch(0.5);
        const Batch u = x * Batch(camera.invWidth) - Batch(0.5);
        const Batch v = (Batch(double(camera.height - 1)) - y) * Batch(camera.invHeight) - Batch(0.5);
        if (camera.type == CameraType::Orthographic) {
            store(broadcast(camera.location) + u * right + v * up, packet.originX, packet.originY, packet.originZ, first);
            store(broadcast(normalize(camera.direction)), packet.directionX, packet.directionY, packet.directionZ, first);
            continue;
        }
        const Vec3<Batch> d = broadcast(camera.direction) + u * right + v * up;
        store(broadcast(camera.location), packet.originX, packet.originY, packet.originZ, first);
        store((Batch(1.0) / length(d)) * d, packet.directionX, packet.directionY, packet.directionZ, first);
    }
}

}  // namespace

template <>
const PrimaryRayKernels& primaryRayKernels<isaOfArch<Arch>()>() {
    static constexpr PrimaryRayKernels kernels{block};
    return kernels;
}

}  // namespace shadecheck::render
