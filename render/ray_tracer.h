// Ray queries over a scene with Embree 3: spheres and boxes as user geometry intersected in double
// precision (as POV-Ray does), meshes as Embree triangles with the hit refined in double, planes
// (unbounded) in double beside the BVH; single rays and 16-ray packets.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "models/isa.h"
#include "render/camera.h"
#include "render/embree_handles.h"
#include "render/scene.h"

namespace shadecheck::render {

struct Hit {
    double t = 0.0;
    int object = -1;
    Vec3d normal;  // the shape's raw unit normal (not yet flipped toward the ray)
};

// One shape's double-precision description (Embree user data).
struct Primitive {
    ShapeType shape = ShapeType::Sphere;
    Vec3d center;
    double radius = 1.0;
    Vec3d normal;
    double distance = 0.0;
    Vec3d lower, upper;  // box, corners sorted per axis
    const Mesh* mesh = nullptr;
    std::vector<Vec3d> unitNormals;  // smooth mesh: its vertex normals normalised in double, once
    unsigned object = 0;
    bool castsShadow = true;
};

// Up to kPacketSize rays traced together (Embree's rtcIntersect16 / rtcOccluded16): coherent rays,
// such as a block of pixels or their shadow rays toward one light, share one BVH traversal.
inline constexpr int kPacketSize = 16;
// A packet of primary rays is a square block of pixels this many on a side.
inline constexpr int kPacketSide = 4;
static_assert(kPacketSide * kPacketSide == kPacketSize);

struct RayPacket {
    std::array<Ray, kPacketSize> rays{};
    std::array<double, kPacketSize> tMax{};  // occlusion queries only
    std::uint32_t active = 0;                // bit k set: lane k carries a ray
};

using PacketHits = std::array<std::optional<Hit>, kPacketSize>;

class RayTracer {
public:
    // Embree's kernels held to `isa` (by default SHADECHECK_ISA, else the CPU's widest).
    explicit RayTracer(const Scene& scene, Isa isa = selectedIsa());
    RayTracer(const RayTracer&) = delete;
    RayTracer& operator=(const RayTracer&) = delete;

    // Nearest hit with t ≥ tMin (POV-Ray: 1e-4 for every ray).
    std::optional<Hit> intersect(const Ray& ray, double tMin) const;

    // True if a shadow-casting object lies at tMin < t < tMax along the ray.
    bool occluded(const Ray& ray, double tMin, double tMax) const;

    // The same for every active lane of a packet, as one Embree packet query: hits[k] equals
    // intersect(rays[k], tMin) (inactive lanes get no hit); bit k of the result equals
    // occluded(rays[k], tMin, tMax[k]).
    void intersect(const RayPacket& packet, double tMin, PacketHits& hits) const;
    std::uint32_t occluded(const RayPacket& packet, double tMin) const;

    Isa isa() const { return isa_; }
    // 16 where Embree traces a packet in one go, 8 or 4 where it splits it (a lower ISA).
    int nativePacketWidth() const { return device_.nativePacketWidth(); }

private:
    struct PlaneHit {
        double t = std::numeric_limits<double>::infinity();
        int object = -1;  // none
    };
    // The nearest plane root ≥ tMin; whether a shadow-casting plane has a root in (tMin, tMax).
    PlaneHit nearestPlane(const Ray& ray, double tMin) const;
    bool planeOccludes(const Ray& ray, double tMin, double tMax) const;

    Isa isa_;
    EmbreeDevice device_;
    SceneHandle scene_;
    std::vector<Primitive> primitives_;
    std::vector<unsigned> planes_;  // objects tested outside Embree
};

}  // namespace shadecheck::render
