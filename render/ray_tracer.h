// Ray queries over a scene, single rays and 16-ray packets: with Embree 3, spheres and boxes as user
// geometry intersected in double precision (as POV-Ray does), meshes as Embree triangles with the
// hit refined in double, planes (unbounded) in double beside the BVH; a small analytic scene as a
// ShapeList, no BVH, its packets on SIMD double batches.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "models/isa.h"
#include "render/camera.h"
#include "render/embree_handles.h"
#include "render/embree_packet.h"
#include "render/ray_packet.h"
#include "render/scene.h"
#include "render/shape_list.h"
#include "render/shape_roots.h"

namespace shadecheck::render {

struct EmbreeLaneKernels;
struct TriangleHitKernels;

// One shape's double-precision description (Embree user data).
struct Primitive {
    ShapeType shape = ShapeType::Sphere;
    SphereShape sphere;
    BoxShape box;
    const Mesh* mesh = nullptr;
    std::vector<Vec3d> unitNormals;  // smooth mesh: its vertex normals normalised in double, once
    unsigned object = 0;
    bool castsShadow = true;
};

// How a RayTracer finds hits: Automatic tests the shapes of a small analytic scene one after
// another (ShapeList::suits) and puts any other scene in Embree's BVH; Bvh always uses Embree.
// Both give the same hits (up to which of two shapes at exactly the same root wins).
enum class Acceleration { Automatic, Bvh };

class RayTracer {
public:
    // Embree's kernels and the shape list's held to `isa` (by default SHADECHECK_ISA, else the
    // CPU's widest).
    explicit RayTracer(const Scene& scene, Isa isa = selectedIsa(),
                       Acceleration acceleration = Acceleration::Automatic);
    RayTracer(const RayTracer&) = delete;
    RayTracer& operator=(const RayTracer&) = delete;

    // Nearest hit with t ≥ tMin (POV-Ray: 1e-4 for every ray).
    std::optional<Hit> intersect(const Ray& ray, double tMin) const;

    // True if a shadow-casting object lies at tMin < t < tMax along the ray.
    bool occluded(const Ray& ray, double tMin, double tMax) const;

    // The same for every active lane of a packet, as one Embree packet query or one pass of the
    // shape list's kernels: hits.get(k) equals intersect(packet.ray(k), tMin) (inactive lanes get
    // no hit); bit k of the result equals occluded(packet.ray(k), tMin, packet.tMax[k]).
    void intersect(const RayPacket& packet, double tMin, PacketHits& hits) const;
    std::uint32_t occluded(const RayPacket& packet, double tMin) const;

    Isa isa() const { return isa_; }
    // Whether the scene's shapes are tested one after another (no BVH) rather than in Embree.
    bool usesShapeList() const { return shapes_.has_value(); }
    // Embree's scene where it holds triangles alone, else null (a shape list, or user geometry,
    // whose callbacks need this tracer's own query context): what a benchmark may query directly
    // to time Embree alone. The planes are not in it; they are planes().
    RTCScene triangleScene() const { return shapes_ || holdsUserGeometry_ ? nullptr : scene_.get(); }
    const ShapeList& planes() const { return planes_; }
    // 16 where Embree traces a packet in one go, 8 or 4 where it splits it (a lower ISA).
    int nativePacketWidth() const { return device_.nativePacketWidth(); }

private:
    Isa isa_;
    EmbreeDevice device_;
    SceneHandle scene_;
    std::vector<Primitive> primitives_;
    ShapeList planes_;                        // tested beside Embree's BVH
    std::optional<ShapeList> shapes_;         // set: no Embree scene, every query goes to the list
    bool holdsUserGeometry_ = false;          // spheres or boxes in Embree's scene
    std::optional<SceneBox> box_;             // around Embree's scene, where it is bounded
    const EmbreeLaneKernels* embreeLanes_;    // Embree's packets set up on `isa_`
    const TriangleHitKernels* triangleHits_;  // a packet's mesh hits refined on `isa_`
};

}  // namespace shadecheck::render
