// The double batches of the instruction set a renderer kernel translation unit is built for
// (shadecheck_add_isa_kernels), and a packet's lane arrays seen as chunks of them. Include only in
// those units: everything here has internal linkage, one copy in each ISA's object.
#pragma once

#include <array>
#include <cstdint>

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

// A packet's lane bits (lane k at bit k) and a chunk's mask, each way in one or two instructions:
// AVX-512's masks are the bits themselves, SSE's and AVX's give theirs by movemask.
constexpr std::uint32_t kChunkBits = (1u << kWidth) - 1u;
inline std::uint32_t bitsOf(const Mask& m, int chunk) {
#if defined(__AVX512F__)
    const auto bits = std::uint32_t(static_cast<__mmask8>(m));
#elif defined(__AVX__)
    const auto bits = std::uint32_t(_mm256_movemask_pd(m));
#else
    const auto bits = std::uint32_t(_mm_movemask_pd(m));
#endif
    return bits << (chunk * kWidth);
}
#if !defined(__AVX512F__)
// Each pattern of a chunk's bits as lane values (1 on, 0 off): compile-time constants, since
// nothing in a kernel's object may run before its ISA is known to be there.
constexpr auto kLanePatterns = [] {
    std::array<std::array<double, kWidth>, std::size_t(1) << kWidth> patterns{};
    for (std::size_t bits = 0; bits < patterns.size(); ++bits)
        for (int k = 0; k < kWidth; ++k) patterns[bits][std::size_t(k)] = (bits >> k) & 1u ? 1.0 : 0.0;
    return patterns;
}();
#endif
inline Mask maskOf(std::uint32_t bits, int chunk) {
    const std::uint32_t lanes = (bits >> (chunk * kWidth)) & kChunkBits;
#if defined(__AVX512F__)
    return Mask(__mmask8(lanes));
#else
    return Batch::load_unaligned(kLanePatterns[lanes].data()) != Batch(0.0);
#endif
}

inline Vec3<Batch> origins(const RayPacket& p, int chunk) { return load(p.originX, p.originY, p.originZ, chunk); }
inline Vec3<Batch> directions(const RayPacket& p, int chunk) {
    return load(p.directionX, p.directionY, p.directionZ, chunk);
}

}  // namespace
}  // namespace shadecheck::render
