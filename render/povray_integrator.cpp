#include "render/povray_integrator.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <numbers>
#include <utility>

#include "render/lights.h"
#include "render/packet_lighting.h"
#include "render/povray_depths.h"

namespace shadecheck::render {
namespace {

constexpr double kEpsilon = 1e-10;

bool nearZero(const Rgbd& c) { return std::abs(c.r) < kEpsilon && std::abs(c.g) < kEpsilon && std::abs(c.b) < kEpsilon; }

// The object's per-light finish as the BRDF that the validators judge (models/povray_finish.h).
PovrayFinish<double> lightFinishOf(const Object& object) {
    const Finish& f = object.finish;
    return {.pigment = object.pigment,
            .diffuse = f.diffuse,
            .brilliance = f.brilliance,
            .phong = f.phong,
            .phongSize = f.phongSize,
            .specular = f.specular,
            .specularExponent = povraySpecularExponent(f.roughness),
            .metallic = f.metallic};
}

// The finish terms a path compiled for `Features` evaluates.
constexpr PovrayTermsUsed termsUsed(unsigned features) {
    return {.brilliance = (features & kBrilliance) != 0,
            .highlights = (features & kHighlights) != 0,
            .metallic = (features & kMetallic) != 0};
}

}  // namespace

const PacketLightingKernels& packetLightingKernelsFor(Isa isa) {
    return withKernelIsa(
        isa, [](auto kernel) -> const PacketLightingKernels& { return packetLightingKernels<kernel.value>(); });
}

double povrayFresnel(double c, double ior) {
    const double g2 = ior * ior + c * c - 1.0;
    if (g2 <= 0.0) return 1.0;
    const double g = std::sqrt(g2);
    const double a = (g - c) / (g + c);
    const double b = (c * (g + c) - 1.0) / (c * (g - c) + 1.0);
    return std::clamp(0.5 * a * a * (1.0 + b * b), 0.0, 1.0);
}

PovrayIntegrator::PovrayIntegrator(const Scene& scene, const RayTracer& tracer, DistantApproximation distant)
    : scene_(scene), tracer_(tracer), packetLighting_(&packetLightingKernelsFor(tracer.isa())) {
    lightFinishes_.reserve(scene.objects.size());
    ambientAndEmission_.reserve(scene.objects.size());
    for (const Object& object : scene.objects) {
        lightFinishes_.push_back(lightFinishOf(object));
        ambientAndEmission_.push_back(ambientAndEmission(object, scene.global.ambientLight));
    }
    if (!distant.enabled) return;
    const CameraSpec& camera = scene.camera;
    const Vec3d centre = camera.lookAt ? *camera.lookAt : camera.location + normalize(camera.direction.value_or(Vec3d{0, 0, 1}));
    const Vec3d toViewer = normalize(camera.location - centre);
    for (const Light& light : scene.lights) {
        const Vec3d toLight = light.type == LightType::Parallel ? normalize(light.position - light.pointAt)
                                                                : normalize(light.position - centre);
        constantHalfVectors_.push_back(normalize(toLight + toViewer));
    }
}

template <unsigned Features>
Rgbd PovrayIntegrator::traceWith(const Ray& ray, int level, double weight) const {
    // Max depth and ADC return black, not the background (§4.3).
    if (level >= scene_.global.maxTraceLevel || weight < scene_.global.adcBailout) return Rgbd(0.0);
    const auto hit = tracer_.intersect(ray, kMinIsectDepth);
    if (!hit) return scene_.global.background;
    return shade<Features>(ray, *hit, level + 1, weight);
}

PovrayIntegrator::SurfacePoint PovrayIntegrator::surfaceAt(const Ray& ray, const Hit& hit) {
    const Vec3d& d = ray.direction;
    // §2.1: flip the normal toward the viewer before any lighting.
    return {ray.origin + hit.t * d, dot(hit.normal, d) > 0.0 ? -hit.normal : hit.normal};
}

Rgbd PovrayIntegrator::ambientAndEmission(const Object& object, const Rgbd& ambientLight) {
    const Rgbd& pigment = object.pigment;
    return pigment * object.finish.ambient * ambientLight + pigment * object.finish.emission;
}

template <unsigned Features>
void PovrayIntegrator::queryLight(const Light& light, const SurfacePoint& s, LightQuery& q) const {
    q.contributes = q.needsShadowRay = false;
    // §3.1-3.3: direction toward the light, distance and attenuated colour.
    q.sample = (Features & kAttenuation) ? sampleLight(light, s.point) : sampleUnattenuatedLight(light, s.point);
    if (nearZero(q.sample.color)) return;
    // §2.4: lights behind the (viewer-facing) surface contribute nothing at all.
    q.cosThetaI = dot(s.normal, q.sample.toLight);
    if (q.cosThetaI < kBackFaceEpsilon) return;
    q.contributes = true;
    q.needsShadowRay = (Features & kShadows) && !light.shadowless;
}

template <unsigned Features>
void PovrayIntegrator::addLightContribution(const Object& object, std::size_t lightIndex, const LightQuery& q,
                                            const Vec3d& normal, const Vec3d& d, Rgbd& total) const {
    constexpr PovrayTermsUsed used = termsUsed(Features);
    const Vec3d& toLight = q.sample.toLight;
    const Vec3d toViewer = -d;
    const PovrayLightGeometry<double> geometry{
        normal, toLight, toViewer, constantHalfVectors_.empty() ? toLight + toViewer : constantHalfVectors_[lightIndex]};
    const PovrayFinish<double>& finish = lightFinishes_[std::size_t(&object - scene_.objects.data())];
    // Fill lights give no highlights (§3.4).
    total += finish.lightRadiance<used>(q.cosThetaI, geometry, !scene_.lights[lightIndex].shadowless) * q.sample.color;
}

template <unsigned Features>
Rgbd PovrayIntegrator::directLight(const Object& object, const SurfacePoint& s, const Vec3d& d) const {
    Rgbd sum(0.0);
    LightQuery q;
    for (std::size_t lightIndex = 0; lightIndex < scene_.lights.size(); ++lightIndex) {
        queryLight<Features>(scene_.lights[lightIndex], s, q);
        if (!q.contributes) continue;
        if (q.needsShadowRay &&
            tracer_.occluded({s.point, q.sample.toLight}, kShadowTolerance, q.sample.distance - kShadowTolerance))
            continue;
        addLightContribution<Features>(object, lightIndex, q, s.normal, d, sum);
    }
    return sum;
}

template <unsigned Features>
Rgbd PovrayIntegrator::shade(const Ray& ray, const Hit& hit, int level, double weight) const {
    const Object& object = scene_.objects[hit.object];
    const SurfacePoint s = surfaceAt(ray, hit);
    Rgbd color = ambientAndEmission_[std::size_t(hit.object)];
    color += directLight<Features>(object, s, ray.direction);
    return addReflection<Features>(ray, object, s, level, weight, color);
}

template <unsigned Features>
Rgbd PovrayIntegrator::addReflection(const Ray& ray, const Object& object, const SurfacePoint& s, int level,
                                     double weight, Rgbd color) const {
    const Finish& f = object.finish;
    const Reflection& r = f.reflection;
    if (!(Features & kReflection) || !r.enabled()) return color;
    const Vec3d& d = ray.direction;
    const Vec3d& normal = s.normal;
    // §4.2: reflectivity and the child ray's weight.
    const double cosTheta = -dot(d, normal);
    Rgbd rho;
    double childWeight = 0.0;
    if (!r.fresnel) {
        const double fr = std::pow(1.0 - cosTheta, r.falloff);
        if (std::abs(fr) < kEpsilon) rho = r.min;
        else if (std::abs(fr - 1.0) < kEpsilon) rho = r.max;
        else rho = fr * r.max + (1.0 - fr) * r.min;
        childWeight = weight * std::max(maxChannel(r.max), maxChannel(r.min));
    } else {
        const double reflectance = povrayFresnel(cosTheta, f.ior);
        rho = reflectance * r.max + (1.0 - reflectance) * r.min;
        childWeight = weight * maxChannel(rho);
    }
    if ((Features & kMetallic) && r.metallic != 0.0) rho *= povrayMetallicTint(r.metallic, cosTheta, object.pigment);
    if (rho.r == 0.0 && rho.g == 0.0 && rho.b == 0.0) return color;
    const Vec3d reflected = normalize(d - 2.0 * dot(d, normal) * normal);
    Rgbd traced = traceWith<Features>({s.point, reflected}, level, childWeight);
    if (r.exponent != 1.0) traced = perChannel(traced, [&](double x) { return std::pow(x, 1.0 / r.exponent); });
    return color + rho * traced;
}

template <unsigned Features>
void PovrayIntegrator::tracePacketWith(const RayPacket& packet, PacketScratch& scratch,
                                       std::array<Rgbd, kPacketSize>& colors) const {
    constexpr int level = 0;
    constexpr double weight = 1.0;
    colors.fill(Rgbd(0.0));
    // As traceWith at level 0: max depth and ADC return black (§4.3).
    if (level >= scene_.global.maxTraceLevel || weight < scene_.global.adcBailout) return;
    PacketHits& hits = scratch.hits;
    tracer_.intersect(packet, kMinIsectDepth, hits);
    std::array<SurfacePoint, kPacketSize>& surfaces = scratch.surfaces;
    std::array<Rgbd, kPacketSize>& direct = scratch.direct;
    std::uint32_t shaded = 0;
    for (int k = 0; k < kPacketSize; ++k) {
        if (!((packet.active >> k) & 1u)) continue;
        if (!hits.hit(k)) {
            colors[k] = scene_.global.background;
            continue;
        }
        shaded |= 1u << k;
    }
    if (!shaded) return;
    if constexpr (!(Features & kAttenuation)) {
        // Every lane at once on SIMD batches (spot and fade attenuation are not there).
        const PacketLightingInputs inputs{scene_.lights,
                                          lightFinishes_,
                                          constantHalfVectors_,
                                          &tracer_,
                                          (Features & kShadows) != 0,
                                          (Features & kReflection) != 0};
        packetLighting_->directLight[PacketLightingKernels::termsIndex(termsUsed(Features))](inputs, packet, shaded,
                                                                                             scratch);
    } else {
        for (int k = 0; k < kPacketSize; ++k)
            if ((shaded >> k) & 1u) surfaces[k] = surfaceAt(packet.ray(k), hits.at(k));
        // Per light, in the scalar path's order: the queries, one shadow packet, the contributions.
        direct.fill(Rgbd(0.0));
        std::array<LightQuery, kPacketSize>& queries = scratch.queries;
        RayPacket& shadow = scratch.shadow;
        for (std::size_t lightIndex = 0; lightIndex < scene_.lights.size(); ++lightIndex) {
            shadow.active = 0;
            for (int k = 0; k < kPacketSize; ++k) {
                if (!((shaded >> k) & 1u)) continue;
                queryLight<Features>(scene_.lights[lightIndex], surfaces[k], queries[k]);
                if (!queries[k].needsShadowRay) continue;
                shadow.set(k, {surfaces[k].point, queries[k].sample.toLight});
                shadow.tMax[k] = queries[k].sample.distance - kShadowTolerance;
                shadow.active |= 1u << k;
            }
            const std::uint32_t blocked = shadow.active ? tracer_.occluded(shadow, kShadowTolerance) : 0u;
            for (int k = 0; k < kPacketSize; ++k) {
                if (!((shaded >> k) & 1u) || !queries[k].contributes || ((blocked >> k) & 1u)) continue;
                addLightContribution<Features>(scene_.objects[hits.object[k]], lightIndex, queries[k],
                                               surfaces[k].normal, packet.ray(k).direction, direct[k]);
            }
        }
    }
    for (int k = 0; k < kPacketSize; ++k) {
        if (!((shaded >> k) & 1u)) continue;
        Rgbd color = ambientAndEmission_[std::size_t(hits.object[k])];
        color += direct[k];
        if constexpr (Features & kReflection)
            color = addReflection<Features>(packet.ray(k), scene_.objects[hits.object[k]], surfaces[k], level + 1,
                                            weight, color);
        colors[k] = color;
    }
}

namespace {

template <unsigned... Sets>
constexpr std::array<PovrayPath, sizeof...(Sets)> makePaths(std::integer_sequence<unsigned, Sets...>) {
    return {&PovrayIntegrator::traceWith<Sets>...};
}

template <unsigned... Sets>
constexpr std::array<PovrayPacketPath, sizeof...(Sets)> makePacketPaths(std::integer_sequence<unsigned, Sets...>) {
    return {&PovrayIntegrator::tracePacketWith<Sets>...};
}

// One compiled path per feature set, indexed by the set's bits.
constexpr auto kPaths = makePaths(std::make_integer_sequence<unsigned, kAllFeatures + 1>{});
constexpr auto kPacketPaths = makePacketPaths(std::make_integer_sequence<unsigned, kAllFeatures + 1>{});

}  // namespace

PovrayPath povrayPathFor(unsigned features) { return kPaths.at(features & kAllFeatures); }

PovrayPacketPath povrayPacketPathFor(unsigned features) { return kPacketPaths.at(features & kAllFeatures); }

}  // namespace shadecheck::render
