// The shapes of a small analytic scene tested one after another, with no BVH (POV-Ray too leaves a
// scene below its bounding threshold unbounded): single rays in double, and 16-ray packets on the
// selected ISA's SIMD double batches with the same formulas in the same order, so every lane's hit
// equals the single-ray one to the bit. For a few spheres, planes and boxes this is several times
// faster than Embree's user geometry, which calls back once per lane.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "models/isa.h"
#include "render/ray_packet.h"
#include "render/scene.h"
#include "render/shape_roots.h"

namespace shadecheck::render {

struct ShapeListKernels;

class ShapeList {
public:
    template <typename Shape>
    struct Entry {
        Shape shape;
        unsigned object = 0;  // its index in the scene
        bool castsShadow = true;
    };

    // The nearest root found so far along one ray.
    struct Nearest {
        double t = std::numeric_limits<double>::infinity();
        int object = -1;  // none
        Vec3d normal;
    };

    // Scenes with no mesh and at most this many bounded shapes (spheres, boxes). Measured with
    // `shadecheck_bench_render --ours-only [--bvh]` on a plane and n spheres, 1024², one thread:
    // with 8 spheres the list renders 1.3× faster than Embree with AVX-512 (2.5× on primary rays
    // alone), 1.1× with AVX2 and as fast with SSE2, whose 2 double lanes make it the crossover
    // there. Every analytic reference scene has at most 4.
    static constexpr std::size_t kMaxBoundedShapes = 8;
    static bool suits(const Scene& scene);

    // The scene's shapes, packets on `isa`'s kernels. The scene must suit.
    ShapeList(const Scene& scene, Isa isa);
    // The scene's planes alone, any scene: the shapes a BVH cannot bound, tested beside it.
    static ShapeList planesOf(const Scene& scene, Isa isa);

    // As RayTracer's queries of the same name; the packet intersect writes every lane of `hits`.
    std::optional<Hit> intersect(const Ray& ray, double tMin) const;
    bool occluded(const Ray& ray, double tMin, double tMax) const;
    void intersect(const RayPacket& packet, double tMin, PacketHits& hits) const;
    std::uint32_t occluded(const RayPacket& packet, double tMin) const;

    // Tie order, single rays and packets alike: planes, then spheres, then boxes, each in scene
    // order; the first shape at the nearest root wins.
    const std::vector<Entry<PlaneShape>>& planes() const { return planes_; }
    const std::vector<Entry<SphereShape>>& spheres() const { return spheres_; }
    const std::vector<Entry<BoxShape>>& boxes() const { return boxes_; }

    // The first of `roots` in [tMin, nearest.t), if any, becomes the nearest (of `object`).
    static void takeFirstNearer(const Roots& roots, double tMin, unsigned object, Nearest& nearest) {
        for (int k = 0; k < roots.count; ++k) {
            if (roots.t[k] >= tMin && roots.t[k] < nearest.t) {
                nearest = {roots.t[k], int(object), roots.normal[k]};
                return;
            }
        }
    }
    // Whether one of `roots` lies in (tMin, tMax).
    static bool anyWithin(const Roots& roots, double tMin, double tMax) {
        for (int k = 0; k < roots.count; ++k)
            if (roots.t[k] > tMin && roots.t[k] < tMax) return true;
        return false;
    }

private:
    ShapeList(const Scene& scene, Isa isa, bool planesOnly);

    std::vector<Entry<PlaneShape>> planes_;
    std::vector<Entry<SphereShape>> spheres_;
    std::vector<Entry<BoxShape>> boxes_;
    const ShapeListKernels* kernels_;
};

}  // namespace shadecheck::render
