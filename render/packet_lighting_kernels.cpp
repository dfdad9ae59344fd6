// PacketLightingKernels for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA). Each step follows the scalar one in
// povray_integrator.cpp and lights.h operation for operation: surfaceAt, queryLight with
// sampleUnattenuatedLight, addLightContribution. Between the steps the values live in plain lane
// arrays (the shadow packet's among them), so nothing is zeroed per packet, and a chunk of lanes
// none of which is shaded is skipped.
#include <array>
#include <bit>

#include "render/packet_batches.h"
#include "render/packet_lighting.h"
#include "render/povray_depths.h"

namespace shadecheck::render {
namespace {

PovrayFinish<Batch> broadcast(const PovrayFinish<double>& f) {
    return {broadcast(f.pigment), Batch(f.diffuse),  Batch(f.brilliance),       Batch(f.phong),
            Batch(f.phongSize),   Batch(f.specular), Batch(f.specularExponent), Batch(f.metallic)};
}

// Each lane's finish, gathered from its object's.
struct LaneFinishes {
    LaneDoubles pigmentR, pigmentG, pigmentB, diffuse, brilliance, phong, phongSize, specular, specularExponent,
        metallic;

    void set(int k, const PovrayFinish<double>& f) {
        pigmentR[k] = f.pigment.r, pigmentG[k] = f.pigment.g, pigmentB[k] = f.pigment.b;
        diffuse[k] = f.diffuse, brilliance[k] = f.brilliance, phong[k] = f.phong, phongSize[k] = f.phongSize;
        specular[k] = f.specular, specularExponent[k] = f.specularExponent, metallic[k] = f.metallic;
    }
    PovrayFinish<Batch> batch(int chunk) const {
        return {{load(pigmentR, chunk), load(pigmentG, chunk), load(pigmentB, chunk)},
                load(diffuse, chunk),
                load(brilliance, chunk),
                load(phong, chunk),
                load(phongSize, chunk),
                load(specular, chunk),
                load(specularExponent, chunk),
                load(metallic, chunk)};
    }
};

template <PovrayTermsUsed Used>
void directLight(const PacketLightingInputs& in, const RayPacket& packet, std::uint32_t shaded,
                 PovrayIntegrator::PacketScratch& scratch) {
    const PacketHits& hits = scratch.hits;
    RayPacket& shadow = scratch.shadow;
    // Each lane's finish: one broadcast when every shaded lane hit the same object (the common
    // case), else gathered (lanes not shaded get object 0's; their results are never stored).
    const int firstShaded = std::countr_zero(shaded);
    const int object = hits.object[firstShaded];
    bool oneObject = true;
    for (int k = 0; k < kPacketSize; ++k) oneObject = oneObject && (!((shaded >> k) & 1u) || hits.object[k] == object);
    const PovrayFinish<Batch> sharedFinish = broadcast(in.finishes[std::size_t(object)]);
    LaneFinishes finishes;
    PovrayFinish<Batch> gathered;  // one chunk's gathered finish, where the lanes' objects differ
    if (!oneObject)
        for (int k = 0; k < kPacketSize; ++k)
            finishes.set(k, in.finishes[(shaded >> k) & 1u ? std::size_t(hits.object[k]) : 0u]);

    // surfaceAt: the point (kept as the shadow rays' origins) and the normal flipped toward the
    // viewer (§2.1).
    alignas(64) LaneDoubles normalX, normalY, normalZ, directR, directG, directB;
    for (int c = 0; c < kChunks; ++c) {
        // Only chunks with a shaded lane are ever read. Zeroing every chunk up front became three
        // `rep stos` per packet, a sixth of this function.
        if (((shaded >> (c * kWidth)) & kChunkBits) == 0) continue;
        store(Batch(0.0), directR, c), store(Batch(0.0), directG, c), store(Batch(0.0), directB, c);
        const Vec3<Batch> d = directions(packet, c);
        const Vec3<Batch> n = load(hits.normalX, hits.normalY, hits.normalZ, c);
        const Vec3<Batch> point = origins(packet, c) + load(hits.t, c) * d;
        const Mask away = dot(n, d) > Batch(0.0);
        store(point, shadow.originX, shadow.originY, shadow.originZ, c);
        store({xsimd::select(away, -n.x, n.x), xsimd::select(away, -n.y, n.y), xsimd::select(away, -n.z, n.z)}, normalX,
              normalY, normalZ, c);
    }
    if (in.reflection)
        for (int k = 0; k < kPacketSize; ++k)
            if ((shaded >> k) & 1u)
                scratch.surfaces[k] = {{shadow.originX[k], shadow.originY[k], shadow.originZ[k]},
                                       {normalX[k], normalY[k], normalZ[k]}};

    alignas(64) LaneDoubles cosThetaI;
    for (std::size_t lightIndex = 0; lightIndex < in.lights.size(); ++lightIndex) {
        const Light& light = in.lights[lightIndex];
        const Rgbd& color = light.color;
        // queryLight: a black light contributes nothing anywhere.
        if (std::abs(color.r) < 1e-10 && std::abs(color.g) < 1e-10 && std::abs(color.b) < 1e-10) continue;
        const Vec3d parallelAxis =
            light.type == LightType::Parallel ? normalize(light.pointAt - light.position) : Vec3d{};
        std::uint32_t contributes = 0;
        for (int c = 0; c < kChunks; ++c) {
            const Mask lanes = maskOf(shaded, c);
            if (xsimd::none(lanes)) continue;
            const Vec3<Batch> point = load(shadow.originX, shadow.originY, shadow.originZ, c);
            Vec3<Batch> toLight;
            Batch distance;
            if (light.type == LightType::Parallel) {
                toLight = broadcast(-parallelAxis);
                distance = -dot(broadcast(parallelAxis), broadcast(light.position) - point);
            } else {
                const Vec3<Batch> v = broadcast(light.position) - point;
                distance = length(v);
                toLight = (Batch(1.0) / distance) * v;
            }
            const Batch cosine = dot(load(normalX, normalY, normalZ, c), toLight);
            store(cosine, cosThetaI, c);
            store(toLight, shadow.directionX, shadow.directionY, shadow.directionZ, c);
            store(distance - Batch(kShadowTolerance), shadow.tMax, c);
            contributes |= bitsOf(lanes && !(cosine < Batch(kBackFaceEpsilon)), c);
        }
        const bool castsShadow = in.shadows && !light.shadowless;
        std::uint32_t lit = contributes;
        if (castsShadow && contributes) {
            shadow.active = contributes;
            lit &= ~in.tracer->occluded(shadow, kShadowTolerance);
        }
        // addLightContribution for the lanes lit and not blocked.
        const bool highlights = !light.shadowless;  // fill lights give no highlights (§3.4)
        const Rgb<Batch> lightColor = broadcast(color);
        for (int c = 0; c < kChunks; ++c) {
            const Mask litLanes = maskOf(lit, c);
            if (xsimd::none(litLanes)) continue;
            const Vec3<Batch> toLight = load(shadow.directionX, shadow.directionY, shadow.directionZ, c);
            const Vec3<Batch> toViewer = -directions(packet, c);
            const Vec3<Batch> halfway =
                in.constantHalfVectors.empty() ? toLight + toViewer : broadcast(in.constantHalfVectors[lightIndex]);
            const PovrayLightGeometry<Batch> geometry{load(normalX, normalY, normalZ, c), toLight, toViewer, halfway};
            // By reference where shared: a copy per chunk (320 bytes on AVX2) was an eighth of this loop.
            if (!oneObject) gathered = finishes.batch(c);
            const PovrayFinish<Batch>& finish = oneObject ? sharedFinish : gathered;
            const Rgb<Batch> added =
                finish.template lightRadiance<Used>(load(cosThetaI, c), geometry, highlights) * lightColor;
            store(load(directR, c) + xsimd::select(litLanes, added.r, Batch(0.0)), directR, c);
            store(load(directG, c) + xsimd::select(litLanes, added.g, Batch(0.0)), directG, c);
            store(load(directB, c) + xsimd::select(litLanes, added.b, Batch(0.0)), directB, c);
        }
    }
    for (int k = 0; k < kPacketSize; ++k)
        if ((shaded >> k) & 1u) scratch.direct[k] = {directR[k], directG[k], directB[k]};
}

template <unsigned... Index>
constexpr PacketLightingKernels makeKernels(std::integer_sequence<unsigned, Index...>) {
    return {{&directLight<PovrayTermsUsed{
        .brilliance = (Index & 1u) != 0, .highlights = (Index & 2u) != 0, .metallic = (Index & 4u) != 0}>...}};
}

}  // namespace

template <>
const PacketLightingKernels& packetLightingKernels<kKernelIsa>() {
    static constexpr PacketLightingKernels kernels = makeKernels(std::make_integer_sequence<unsigned, 8>{});
    return kernels;
}

}  // namespace shadecheck::render
