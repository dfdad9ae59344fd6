// The ray rate of tracing alone on a scene, the limit a renderer's own work is measured against:
// the povray integrator's primary packets and, from their first hits, one shadow packet per light,
// prepared beforehand (a band of rows at a time, so that they are in cache as the renderer's are;
// only the queries are timed) and traced with RayTracer's packet queries (Embree's rtcIntersect16
// and rtcOccluded16 with the double-precision shapes and hit refinement, or the shape list; no
// shading), on one thread.
#pragma once

#include <cstddef>
#include <optional>

#include "render/ray_tracer.h"
#include "render/scene.h"

namespace shadecheck::bench {

struct TraceLimit {
    std::size_t primaryRays = 0, shadowRays = 0;
    double primarySeconds = 0.0, shadowSeconds = 0.0;  // medians over the repetitions
    // Embree alone on the same rays (rtcIntersect16 and rtcOccluded16 on prepared float packets,
    // the primary rays cut at their plane hits as RayTracer cuts them, no double precision, no
    // refinement): only where Embree's scene holds triangles alone (RayTracer::triangleScene).
    std::optional<double> embreePrimarySeconds, embreeShadowSeconds;

    std::size_t rays() const { return primaryRays + shadowRays; }
    double seconds() const { return primarySeconds + shadowSeconds; }
};

// Primary rays of 4×4 pixel blocks as the renderer traces them; shadow rays toward every light
// that casts shadows from each hit that faces it and that it lights (N·L ≥ 1e-10 with N toward
// the viewer, colour not black), as the renderer casts them.
TraceLimit measureTraceLimit(const render::Scene& scene, const render::RayTracer& tracer, int width, int height,
                             int repetitions);

}  // namespace shadecheck::bench
