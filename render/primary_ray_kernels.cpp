// PrimaryRayKernels for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA): Camera::primaryRay, operation for operation.
#include "render/packet_batches.h"
#include "render/primary_rays.h"

namespace shadecheck::render {
namespace {

// Each lane's pixel offset within the block: compile-time constants (a dynamic initialiser in a
// kernel's object would run at start-up, on any CPU).
struct LaneOffsets {
    alignas(64) LaneDoubles dx, dy;
};
constexpr LaneOffsets kOffsets = [] {
    LaneOffsets o{};
    for (int k = 0; k < kPacketSize; ++k)
        o.dx[std::size_t(k)] = double(k % kPacketSide), o.dy[std::size_t(k)] = double(k / kPacketSide);
    return o;
}();

void block(const Camera& camera, int x0, int y0, RayPacket& packet) {
    const Vec3<Batch> right = broadcast(camera.right), up = broadcast(camera.up);
    for (int chunk = 0; chunk < kChunks; ++chunk) {
        // i + 0.5 and j − 0.5 are exact in double for any pixel index, as in primaryRay.
        const Batch i = Batch(double(x0)) + load(kOffsets.dx, chunk);
        const Batch j = Batch(double(y0)) + load(kOffsets.dy, chunk);
        const Batch x = i + Batch(0.5);
        const Batch y = j - Batch(0.5);
        const Batch u = x * Batch(camera.invWidth) - Batch(0.5);
        const Batch v = (Batch(double(camera.height - 1)) - y) * Batch(camera.invHeight) - Batch(0.5);
        if (camera.type == CameraType::Orthographic) {
            store(broadcast(camera.location) + u * right + v * up, packet.originX, packet.originY, packet.originZ,
                  chunk);
            store(broadcast(normalize(camera.direction)), packet.directionX, packet.directionY, packet.directionZ,
                  chunk);
            continue;
        }
        const Vec3<Batch> d = broadcast(camera.direction) + u * right + v * up;
        store(broadcast(camera.location), packet.originX, packet.originY, packet.originZ, chunk);
        store((Batch(1.0) / length(d)) * d, packet.directionX, packet.directionY, packet.directionZ, chunk);
    }
}

}  // namespace

template <>
const PrimaryRayKernels& primaryRayKernels<kKernelIsa>() {
    static constexpr PrimaryRayKernels kernels{block};
    return kernels;
}

}  // namespace shadecheck::render
