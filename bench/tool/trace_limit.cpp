#include "bench/tool/trace_limit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "bench/median.h"
#include "render/camera.h"
#include "render/embree_packet.h"
#include "render/lights.h"
#include "render/povray_depths.h"

namespace shadecheck::bench {

using namespace render;

namespace {

// The primary packets of the pixel rows [y0, y1).
std::vector<RayPacket> primaryPackets(const Camera& camera, int width, int y0, int y1) {
    std::vector<RayPacket> packets;
    for (int by = y0; by < y1; by += kPacketSide)
        for (int bx = 0; bx < width; bx += kPacketSide) {
            RayPacket& p = packets.emplace_back();
            for (int k = 0; k < kPacketSize; ++k) {
                const int x = bx + k % kPacketSide, y = by + k / kPacketSide;
                if (x >= width || y >= y1) continue;
                p.set(k, camera.primaryRay(x, y));
                p.active |= 1u << k;
            }
        }
    return packets;
}

std::vector<RayPacket> shadowPackets(const Scene& scene, const std::vector<RayPacket>& primaries,
                                     const std::vector<PacketHits>& hits) {
    std::vector<RayPacket> packets;
    for (std::size_t b = 0; b < primaries.size(); ++b)
        for (const Light& light : scene.lights) {
            if (light.shadowless) continue;
            RayPacket shadow;
            for (int k = 0; k < kPacketSize; ++k) {
                const std::optional<Hit> hit = hits[b].get(k);
                if (!hit) continue;
                const Ray ray = primaries[b].ray(k);
                const Vec3d point = ray.origin + hit->t * ray.direction;
                const Vec3d normal = dot(hit->normal, ray.direction) > 0.0 ? -hit->normal : hit->normal;
                const LightSample s = sampleLight(light, point);
                const bool black = std::abs(s.color.r) < kBackFaceEpsilon && std::abs(s.color.g) < kBackFaceEpsilon &&
                                   std::abs(s.color.b) < kBackFaceEpsilon;
                if (black || dot(normal, s.toLight) < kBackFaceEpsilon) continue;
                shadow.set(k, {point, s.toLight});
                shadow.tMax[k] = s.distance - kShadowTolerance;
                shadow.active |= 1u << k;
            }
            if (shadow.active) packets.push_back(shadow);
        }
    return packets;
}

std::size_t activeRays(const std::vector<RayPacket>& packets) {
    std::size_t n = 0;
    for (const RayPacket& p : packets) n += static_cast<std::size_t>(__builtin_popcount(p.active));
    return n;
}

struct alignas(64) EmbreePrimary {
    int valid[kPacketSize];
    RTCRayHit16 rayhit;
};
struct alignas(64) EmbreeShadow {
    int valid[kPacketSize];
    RTCRay16 ray;
};

// The primary packets as Embree's: each ray cut one float step beyond its nearest plane hit. A
// packet left with no lane on is not kept (it is not to be queried).
std::vector<EmbreePrimary> embreePrimaries(const RayTracer& tracer, const std::vector<RayPacket>& primaries) {
    std::vector<EmbreePrimary> packets;
    packets.reserve(primaries.size());
    for (const RayPacket& primary : primaries) {
        PacketHits planes;
        tracer.planes().intersect(primary, kMinIsectDepth, planes);
        LaneDoubles tMax;
        EmbreePrimary& p = packets.emplace_back();
        if (!setPrimaryLanes(p.rayhit, p.valid, primary, kMinIsectDepth, planes, tMax, nullptr)) packets.pop_back();
    }
    return packets;
}

std::vector<EmbreeShadow> embreeShadows(const std::vector<RayPacket>& shadows) {
    std::vector<EmbreeShadow> packets;
    packets.reserve(shadows.size());
    for (const RayPacket& shadow : shadows) {
        EmbreeShadow& p = packets.emplace_back();
        if (!setShadowLanes(p.ray, p.valid, shadow, shadow.active, kShadowTolerance, nullptr)) packets.pop_back();
    }
    return packets;
}

double seconds(std::chrono::steady_clock::duration d) { return std::chrono::duration<double>(d).count(); }

// Packets are made a band of this many pixel rows at a time: a band's packets and hits (about
// 0.4 MB at 1024 pixels across) stay in cache, as the renderer's one packet does, where a whole
// image's (about 100 MB at 1024²) would be streamed from memory and time the memory instead.
constexpr int kBandRows = 4 * kPacketSide;

}  // namespace

TraceLimit measureTraceLimit(const Scene& scene, const RayTracer& tracer, int width, int height, int repetitions) {
    const Camera camera = makeCamera(scene.camera, width, height);
    TraceLimit limit;
    std::vector<double> primaryTimes, shadowTimes, embreePrimaryTimes, embreeShadowTimes;
    const RTCScene triangles = tracer.triangleScene();
    for (int r = 0; r < repetitions; ++r) {
        std::size_t primaryRays = 0, shadowRays = 0;
        std::chrono::steady_clock::duration primary{}, shadow{}, embreePrimary{}, embreeShadow{};
        for (int y0 = 0; y0 < height; y0 += kBandRows) {
            const std::vector<RayPacket> primaries =
                primaryPackets(camera, width, y0, std::min(height, y0 + kBandRows));
            std::vector<PacketHits> hits(primaries.size());
            const auto start = std::chrono::steady_clock::now();
            for (std::size_t b = 0; b < primaries.size(); ++b) tracer.intersect(primaries[b], kMinIsectDepth, hits[b]);
            const auto traced = std::chrono::steady_clock::now();
            const std::vector<RayPacket> shadows = shadowPackets(scene, primaries, hits);
            const auto prepared = std::chrono::steady_clock::now();
            for (const RayPacket& p : shadows) tracer.occluded(p, kShadowTolerance);
            shadow += std::chrono::steady_clock::now() - prepared;
            primary += traced - start;
            primaryRays += activeRays(primaries);
            shadowRays += activeRays(shadows);
            if (!triangles) continue;
            RTCIntersectContext context;
            rtcInitIntersectContext(&context);
            context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
            std::vector<EmbreePrimary> rawPrimaries = embreePrimaries(tracer, primaries);
            std::vector<EmbreeShadow> rawShadows = embreeShadows(shadows);
            const auto rawStart = std::chrono::steady_clock::now();
            for (EmbreePrimary& p : rawPrimaries) rtcIntersect16(p.valid, triangles, &context, &p.rayhit);
            const auto rawTraced = std::chrono::steady_clock::now();
            for (EmbreeShadow& p : rawShadows) rtcOccluded16(p.valid, triangles, &context, &p.ray);
            embreeShadow += std::chrono::steady_clock::now() - rawTraced;
            embreePrimary += rawTraced - rawStart;
        }
        primaryTimes.push_back(seconds(primary));
        shadowTimes.push_back(seconds(shadow));
        embreePrimaryTimes.push_back(seconds(embreePrimary));
        embreeShadowTimes.push_back(seconds(embreeShadow));
        limit.primaryRays = primaryRays;
        limit.shadowRays = shadowRays;
    }
    limit.primarySeconds = median(primaryTimes);
    limit.shadowSeconds = median(shadowTimes);
    if (triangles) {
        limit.embreePrimarySeconds = median(embreePrimaryTimes);
        limit.embreeShadowSeconds = median(embreeShadowTimes);
    }
    return limit;
}

}  // namespace shadecheck::bench
