#include "render/direct_integrator.h"

#include <stdexcept>

#include "models/frame.h"
#include "models/registry.h"
#include "render/lights.h"
#include "render/povray_depths.h"

namespace shadecheck::render {

std::vector<ModelHandle> materialHandles(const Scene& scene, const char* integrator) {
    std::vector<ModelHandle> handles;
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const auto& material = scene.objects[k].material;
        if (!material)
            throw std::invalid_argument(scene.file.string() + ": /objects/" + std::to_string(k) +
                                        ": the " + integrator + " integrator needs a 'material'");
        handles.push_back(findModel(material->model)->create(material->parameters));
    }
    return handles;
}

DirectIntegrator::DirectIntegrator(const Scene& scene, const RayTracer& tracer)
    : scene_(scene), tracer_(tracer), models_(materialHandles(scene, "direct")) {}

Rgbd DirectIntegrator::trace(const Ray& ray) const {
    const auto hit = tracer_.intersect(ray, kMinIsectDepth);
    if (!hit) return scene_.global.background;
    const Vec3d& d = ray.direction;
    const Vec3d point = ray.origin + hit->t * d;
    const Vec3d normal = dot(hit->normal, d) > 0.0 ? -hit->normal : hit->normal;
    const Frame<double> frame = Frame<double>::fromNormal(normal);
    const Vec3d wo = frame.toLocal(-d);
    const ModelHandle& model = models_[hit->object];
    Rgbd sum(0.0);
    for (const Light& light : scene_.lights) {
        const LightSample ls = sampleLight(light, point);
        const double cosThetaI = dot(normal, ls.toLight);
        if (cosThetaI < kBackFaceEpsilon) continue;
        if (!light.shadowless &&
            tracer_.occluded({point, ls.toLight}, kShadowTolerance, ls.distance - kShadowTolerance))
            continue;
        sum += model.eval(frame.toLocal(ls.toLight), wo) * ls.color * cosThetaI;
    }
    return sum;
}

}  // namespace shadecheck::render
