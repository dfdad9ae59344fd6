#include "bench/tool/trace_limit.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "bench/median.h"
#include "render/camera.h"
#include "render/lights.h"
#include "render/povray_depths.h"

namespace shadecheck::bench {

using namespace render;

namespace {

std::vector<RayPacket> primaryPackets(const Scene& scene, int width, int height) {
    const Camera camera = makeCamera(scene.camera, width, height);
    std::vector<RayPacket> packets;
    for (int y0 = 0; y0 < height; y0 += kPacketSide)
        for (int x0 = 0; x0 < width; x0 += kPacketSide) {
            RayPacket& p = packets.emplace_back();
            for (int k = 0; k < kPacketSize; ++k) {
                const int x = x0 + k % kPacketSide, y = y0 + k / kPacketSide;
                if (x >= width || y >= height) continue;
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

template <typename F>
double medianSeconds(int repetitions, F&& f) {
    std::vector<double> times;
    for (int r = 0; r < repetitions; ++r) {
        const auto start = std::chrono::steady_clock::now();
        f();
        times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return median(times);
}

}  // namespace

TraceLimit measureTraceLimit(const Scene& scene, const RayTracer& tracer, int width, int height, int repetitions) {
    const std::vector<RayPacket> primaries = primaryPackets(scene, width, height);
    std::vector<PacketHits> hits(primaries.size());
    TraceLimit limit;
    limit.primaryRays = activeRays(primaries);
    limit.primarySeconds = medianSeconds(repetitions, [&] {
        for (std::size_t b = 0; b < primaries.size(); ++b) tracer.intersect(primaries[b], kMinIsectDepth, hits[b]);
    });
    const std::vector<RayPacket> shadows = shadowPackets(scene, primaries, hits);
    limit.shadowRays = activeRays(shadows);
    limit.shadowSeconds = medianSeconds(repetitions, [&] {
        for (const RayPacket& p : shadows) tracer.occluded(p, kShadowTolerance);
    });
    return limit;
}

}  // namespace shadecheck::bench
