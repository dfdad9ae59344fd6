// PacketLightingKernels for the instruction set this translation unit is built for
// (shadecheck_add_isa_kernels builds it once per ISA). Each step follows the scalar one in
// povray_integrator.cpp and lights.h operation for operation: surfaceAt, queryLight with
// sampleUnattenuatedLight, addLightContribution.
#include <limits>

#include "models/simd.h"
#include "render/packet_lighting.h"
#include "render/povray_depths.h"

namespace shadecheck::render {
namespace {

using Arch = xsimd::default_arch;
using Batch = xsimd::batch<double, Arch>;
using Mask = xsimd::batch_bool<double, Arch>;
constexpr int kWidth = int(Batch::size);
constexpr int kChunks = kPacketSize / kWidth;
static_assert(kPacketSize % kWidth == 0);

// One value per lane of the packet, aligned for batch loads.
struct alignas(64) LaneValues {
    double v[kPacketSize];
    Batch batch(int chunk) const { return Batch::load_aligned(v + chunk * kWidth); }
};

Batch load(const LaneDoubles& lanes, int chunk) { return Batch::load_aligned(lanes.data() + chunk * kWidth); }
Vec3<Batch> load(const LaneDoubles& x, const LaneDoubles& y, const LaneDoubles& z, int chunk) {
    return {load(x, chunk), load(y, chunk), load(z, chunk)};
}
void store(const Vec3<Batch>& a, LaneDoubles& x, LaneDoubles& y, LaneDoubles& z, int chunk) {
    a.x.store_aligned(x.data() + chunk * kWidth);
    a.y.store_aligned(y.data() + chunk * kWidth);
    a.z.store_aligned(z.data() + chunk * kWidth);
}

struct LaneColors {
    LaneValues r, g, b;
    Rgb<Batch> batch(int chunk) const { return {r.batch(chunk), g.batch(chunk), b.batch(chunk)}; }
    void set(int k, const Rgbd& c) { r.v[k] = c.r, g.v[k] = c.g, b.v[k] = c.b; }
};

Mask laneMask(std::uint32_t bits, int chunk) {
    LaneValues on;
    for (int k = 0; k < kPacketSize; ++k) on.v[k] = (bits >> k) & 1u ? 1.0 : 0.0;
    return on.batch(chunk) != Batch(0.0);
}

Vec3<Batch> broadcast(const Vec3d& v) { return {Batch(v.x), Batch(v.y), Batch(v.z)}; }
Rgb<Batch> broadcast(const Rgbd& c) { return {Batch(c.r), Batch(c.g), Batch(c.b)}; }

// Each lane's finish, gathered from its object's.
struct LaneFinishes {
    LaneColors pigment;
    LaneValues diffuse, brilliance, phong, phongSize, specular, specularExponent, metallic;

    void set(int k, const PovrayFinish<double>& f) {
        pigment.set(k, f.pigment);
        diffuse.v[k] = f.diffuse, brilliance.v[k] = f.brilliance, phong.v[k] = f.phong, phongSize.v[k] = f.phongSize;
        specular.v[k] = f.specular, specularExponent.v[k] = f.specularExponent, metallic.v[k] = f.metallic;
    }
    PovrayFinish<Batch> batch(int chunk) const {
        return {pigment.batch(chunk),   diffuse.batch(chunk),          brilliance.batch(chunk),
                phong.batch(chunk),     phongSize.batch(chunk),        specular.batch(chunk),
                specularExponent.batch(chunk), metallic.batch(chunk)};
    }
};

// Per light: queryLight's direction, distance, cosine and the lanes it lights before shadows.
struct LightQueries {
    Vec3<Batch> toLight[kChunks];
    Batch distance[kChunks], cosThetaI[kChunks];
    Mask contributes[kChunks];
};

template <PovrayTermsUsed Used>
void directLight(const PacketLightingInputs& in, const RayPacket& packet, std::uint32_t shaded,
                 PovrayIntegrator::PacketScratch& scratch) {
    // Each lane's finish (lanes not shaded get object 0's, whose results are never stored; their
    // hits may hold any values, which compute harmlessly).
    const PacketHits& hits = scratch.hits;
    LaneFinishes finishes;
    for (int k = 0; k < kPacketSize; ++k) finishes.set(k, in.finishes[(shaded >> k) & 1u ? std::size_t(hits.object[k]) : 0u]);
    // surfaceAt: the point, and the normal flipped toward the viewer (§2.1), stored as the shadow
    // rays' origins.
    RayPacket& shadow = scratch.shadow;
    Vec3<Batch> point[kChunks], normal[kChunks], toViewer[kChunks];
    Mask lanes[kChunks];
    Rgb<Batch> direct[kChunks];
    for (int c = 0; c < kChunks; ++c) {
        const Vec3<Batch> d = load(packet.directionX, packet.directionY, packet.directionZ, c);
        const Vec3<Batch> n = load(hits.normalX, hits.normalY, hits.normalZ, c);
        point[c] = load(packet.originX, packet.originY, packet.originZ, c) + load(hits.t, c) * d;
        const Mask away = dot(n, d) > Batch(0.0);
        normal[c] = {xsimd::select(away, -n.x, n.x), xsimd::select(away, -n.y, n.y), xsimd::select(away, -n.z, n.z)};
        toViewer[c] = -d;
        lanes[c] = laneMask(shaded, c);
        direct[c] = Rgb<Batch>(Batch(0.0));
        store(point[c], shadow.originX, shadow.originY, shadow.originZ, c);
    }
    if (in.reflection) {
        alignas(64) LaneDoubles nx, ny, nz;
        for (int c = 0; c < kChunks; ++c) store(normal[c], nx, ny, nz, c);
        for (int k = 0; k < kPacketSize; ++k)
            if ((shaded >> k) & 1u)
                scratch.surfaces[k] = {{shadow.originX[k], shadow.originY[k], shadow.originZ[k]}, {nx[k], ny[k], nz[k]}};
    }
    LightQueries q;
    for (std::size_t lightIndex = 0; lightIndex < in.lights.size(); ++lightIndex) {
        const Light& light = in.lights[lightIndex];
        const Rgbd& color = light.color;
        // queryLight: a black light contributes nothing anywhere.
        if (std::abs(color.r) < 1e-10 && std::abs(color.g) < 1e-10 && std::abs(color.b) < 1e-10) continue;
        const bool castsShadow = in.shadows && !light.shadowless;
        std::uint32_t needsShadowRay = 0;
        for (int c = 0; c < kChunks; ++c) {
            if (light.type == LightType::Parallel) {
                const Vec3d axis = normalize(light.pointAt - light.position);
                q.toLight[c] = broadcast(-axis);
                q.distance[c] = -dot(broadcast(axis), broadcast(light.position) - point[c]);
            } else {
                const Vec3<Batch> v = broadcast(light.position) - point[c];
                q.distance[c] = length(v);
                q.toLight[c] = (Batch(1.0) / q.distance[c]) * v;
            }
            q.cosThetaI[c] = dot(normal[c], q.toLight[c]);
            q.contributes[c] = lanes[c] && !(q.cosThetaI[c] < Batch(kBackFaceEpsilon));
            if (!castsShadow) continue;
            store(q.toLight[c], shadow.directionX, shadow.directionY, shadow.directionZ, c);
            (q.distance[c] - Batch(kShadowTolerance)).store_aligned(shadow.tMax.data() + c * kWidth);
            LaneValues on;
            xsimd::select(q.contributes[c], Batch(1.0), Batch(0.0)).store_aligned(on.v);
            for (int k = 0; k < kWidth; ++k)
                if (on.v[k] != 0.0) needsShadowRay |= 1u << (c * kWidth + k);
        }
        std::uint32_t blocked = 0;
        if (needsShadowRay) {
            shadow.active = needsShadowRay;
            blocked = in.tracer->occluded(shadow, kShadowTolerance);
        }
        // addLightContribution for the lanes lit and not blocked.
        const bool highlights = !light.shadowless;  // fill lights give no highlights (§3.4)
        const Rgb<Batch> lightColor = broadcast(color);
        for (int c = 0; c < kChunks; ++c) {
            const Mask lit = q.contributes[c] && !laneMask(blocked, c);
            if (xsimd::none(lit)) continue;
            const Vec3<Batch> halfway =
                in.constantHalfVectors.empty() ? q.toLight[c] + toViewer[c] : broadcast(in.constantHalfVectors[lightIndex]);
            const PovrayLightGeometry<Batch> geometry{normal[c], q.toLight[c], toViewer[c], halfway};
            const Rgb<Batch> added =
                finishes.batch(c).template lightRadiance<Used>(q.cosThetaI[c], geometry, highlights) * lightColor;
            direct[c] += {xsimd::select(lit, added.r, Batch(0.0)), xsimd::select(lit, added.g, Batch(0.0)),
                          xsimd::select(lit, added.b, Batch(0.0))};
        }
    }
    LaneColors sums;
    for (int c = 0; c < kChunks; ++c) {
        direct[c].r.store_aligned(sums.r.v + c * kWidth);
        direct[c].g.store_aligned(sums.g.v + c * kWidth);
        direct[c].b.store_aligned(sums.b.v + c * kWidth);
    }
    for (int k = 0; k < kPacketSize; ++k) {
        if (!((shaded >> k) & 1u)) continue;
        scratch.direct[k] = {sums.r.v[k], sums.g.v[k], sums.b.v[k]};
    }
}

template <unsigned... Index>
constexpr PacketLightingKernels makeKernels(std::integer_sequence<unsigned, Index...>) {
    return {{&directLight<PovrayTermsUsed{.brilliance = (Index & 1u) != 0,
                                          .highlights = (Index & 2u) != 0,
                                          .metallic = (Index & 4u) != 0}>...}};
}

}  // namespace

template <>
const PacketLightingKernels& packetLightingKernels<isaOfArch<Arch>()>() {
    static constexpr PacketLightingKernels kernels = makeKernels(std::make_integer_sequence<unsigned, 8>{});
    return kernels;
}

}  // namespace shadecheck::render
