// The `povray` integrator: POV-Ray 3.7's classic finish, lights, shadows and reflection exactly as
// in shared/reference/povray-3.7-shading.md (§2-§4), in double precision. Each light's diffuse and
// highlights are the `PovrayFinish` BRDF's own terms (models/povray_finish.h), not a copy.
#pragma once

#include <array>
#include <vector>

#include "models/povray_finish.h"
#include "render/lights.h"
#include "render/ray_tracer.h"
#include "render/scene.h"
#include "render/scene_features.h"

namespace shadecheck::render {

struct PacketLightingKernels;

// The lecture's distant light and viewer approximation: with light and viewer far away, L and V
// are the same at every point, so the Blinn-Phong half vector H is one constant per light. Here
// L and V are taken at the camera's look_at point (or 1 unit along its view direction); only
// the half-vector (`specular`) highlight uses them, so its cost in image error is isolated.
struct DistantApproximation {
    bool enabled = false;
};

class PovrayIntegrator {
public:
    // One light seen from a surface point before the shadow test (§3.1-3.3, §2.4).
    struct LightQuery {
        LightSample sample;
        double cosThetaI = 0.0;
        bool contributes = false;     // not black, and in front of the (viewer-facing) surface
        bool needsShadowRay = false;  // contributes, and casts shadows
    };
    // The hit point and the normal flipped toward the viewer (§2.1).
    struct SurfacePoint {
        Vec3d point, normal;
    };
    // The packet path's working arrays: made once per tile and reused by every packet in it
    // (zero-initialising them for every packet cost about a tenth of the trace).
    struct PacketScratch {
        PacketHits hits;
        std::array<SurfacePoint, kPacketSize> surfaces;
        std::array<LightQuery, kPacketSize> queries;
        std::array<Rgbd, kPacketSize> direct;
        RayPacket shadow;
    };

    PovrayIntegrator(const Scene& scene, const RayTracer& tracer, DistantApproximation distant = {});

    // The colour POV-Ray's Trace::TraceRay returns for a ray at trace level `level` carrying
    // `weight` (1 for a primary ray): the general path.
    Rgbd trace(const Ray& ray, int level, double weight) const { return traceWith<kAllFeatures>(ray, level, weight); }

    // The same, compiled for a feature set (scene_features.h) that must include every feature the
    // scene uses. Instantiated in the .cpp for every set.
    template <unsigned Features>
    Rgbd traceWith(const Ray& ray, int level, double weight) const;

    // Primary rays (level 0, weight 1) traced as one packet, with each light's shadow rays as one
    // packet too: colors[k] equals trace(packet.ray(k), 0, 1.0) for every active lane, up to the
    // ulps in which xsimd's pow and acos differ from libm's (the same formulas in the same order,
    // the direct light on SIMD batches, render/packet_lighting.h; scenes with spot or fading
    // lights lane by lane, bit for bit; reflected rays one by one).
    template <unsigned Features>
    void tracePacketWith(const RayPacket& packet, PacketScratch& scratch, std::array<Rgbd, kPacketSize>& colors) const;

private:
    static SurfacePoint surfaceAt(const Ray& ray, const Hit& hit);
    // Ambient and emission (§2.2), the same at every point of an object.
    static Rgbd ambientAndEmission(const Object& object, const Rgbd& ambientLight);
    // Both write into their last argument in place: small structs returned through memory and
    // copied at once stall on store forwarding in the per-lane loops.
    template <unsigned Features>
    void queryLight(const Light& light, const SurfacePoint& s, LightQuery& q) const;
    // Adds the diffuse and highlights of one unshadowed light (§2.3-2.4, §3.4) to `sum`.
    template <unsigned Features>
    void addLightContribution(const Object& object, std::size_t lightIndex, const LightQuery& q, const Vec3d& normal,
                              const Vec3d& viewDirection, Rgbd& sum) const;
    template <unsigned Features>
    Rgbd shade(const Ray& ray, const Hit& hit, int level, double weight) const;
    template <unsigned Features>
    Rgbd directLight(const Object& object, const SurfacePoint& s, const Vec3d& viewDirection) const;
    // `color` plus the reflected ray's contribution (§4).
    template <unsigned Features>
    Rgbd addReflection(const Ray& ray, const Object& object, const SurfacePoint& s, int level, double weight,
                       Rgbd color) const;

    const Scene& scene_;
    const RayTracer& tracer_;
    // One constant unit half vector per light when the distant approximation is on.
    std::vector<Vec3d> constantHalfVectors_;
    // Each object's per-light finish, the BRDF of models/povray_finish.h (built once, not per hit).
    std::vector<PovrayFinish<double>> lightFinishes_;
    std::vector<Rgbd> ambientAndEmission_;         // per object
    const PacketLightingKernels* packetLighting_;  // on the tracer's ISA
};

// The povray path compiled for a feature set: call as (integrator.*path)(ray, 0, 1.0).
using PovrayPath = Rgbd (PovrayIntegrator::*)(const Ray&, int, double) const;
PovrayPath povrayPathFor(unsigned features);

// The packet path compiled for a feature set: call as (integrator.*path)(packet, scratch, colors).
using PovrayPacketPath = void (PovrayIntegrator::*)(const RayPacket&, PovrayIntegrator::PacketScratch&,
                                                    std::array<Rgbd, kPacketSize>&) const;
PovrayPacketPath povrayPacketPathFor(unsigned features);

// Unpolarised dielectric Fresnel reflectance as POV-Ray computes it (§4.2).
double povrayFresnel(double cosTheta, double ior);

}  // namespace shadecheck::render
