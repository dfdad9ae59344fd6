#include "render/shape_list.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "models/isa.h"
#include "render/shape_list_kernels.h"

namespace shadecheck::render {

bool ShapeList::suits(const Scene& scene) {
    std::size_t bounded = 0;
    for (const Object& o : scene.objects) {
        if (o.shape == ShapeType::Mesh) return false;
        if (o.shape != ShapeType::Plane) ++bounded;
    }
    return bounded <= kMaxBoundedShapes;
}

ShapeList::ShapeList(const Scene& scene, Isa isa) : ShapeList(scene, isa, false) {}

ShapeList ShapeList::planesOf(const Scene& scene, Isa isa) { return ShapeList(scene, isa, true); }

ShapeList::ShapeList(const Scene& scene, Isa isa, bool planesOnly)
    : kernels_(&withKernelIsa(
          isa, [](auto kernel) -> const ShapeListKernels& { return shapeListKernels<kernel.value>(); })) {
    if (!planesOnly && !suits(scene))
        throw std::logic_error("ShapeList: the scene has a mesh or too many shapes for a list");
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const Object& o = scene.objects[k];
        if (planesOnly && o.shape != ShapeType::Plane) continue;
        const unsigned object = unsigned(k);
        const bool castsShadow = !o.noShadow;
        switch (o.shape) {
            case ShapeType::Plane:
                planes_.push_back({planeOf(o), object, castsShadow});
                break;
            case ShapeType::Sphere:
                spheres_.push_back({sphereOf(o), object, castsShadow});
                break;
            case ShapeType::Box:
                boxes_.push_back({boxOf(o), object, castsShadow});
                break;
            case ShapeType::Mesh:
                break;
        }
    }
}

std::optional<Hit> ShapeList::intersect(const Ray& ray, double tMin) const {
    Nearest nearest;
    for (const auto& p : planes_) {
        const double t = planeDepth(p.shape, ray);
        if (t >= tMin && t < nearest.t) nearest = {t, int(p.object), p.shape.normal};
    }
    for (const auto& s : spheres_) takeFirstNearer(sphereRoots(s.shape, ray), tMin, s.object, nearest);
    for (const auto& b : boxes_) takeFirstNearer(boxRoots(b.shape, ray), tMin, b.object, nearest);
    if (nearest.object < 0) return std::nullopt;
    return Hit{nearest.t, nearest.object, nearest.normal};
}

bool ShapeList::occluded(const Ray& ray, double tMin, double tMax) const {
    if (!(tMax > tMin)) return false;
    for (const auto& p : planes_) {
        if (!p.castsShadow) continue;
        const double t = planeDepth(p.shape, ray);
        if (t > tMin && t < tMax) return true;
    }
    for (const auto& s : spheres_)
        if (s.castsShadow && anyWithin(sphereRoots(s.shape, ray), tMin, tMax)) return true;
    for (const auto& b : boxes_)
        if (b.castsShadow && anyWithin(boxRoots(b.shape, ray), tMin, tMax)) return true;
    return false;
}

void ShapeList::intersect(const RayPacket& packet, double tMin, PacketHits& hits) const {
    kernels_->intersect(*this, packet, tMin, hits);
}

std::uint32_t ShapeList::occluded(const RayPacket& packet, double tMin) const {
    return kernels_->occluded(*this, packet, tMin);
}

}  // namespace shadecheck::render
