// Renders a scene into a linear float image with one of the integrators, over TBB tiles.
#pragma once

#include <string>

#include "render/image.h"
#include "render/scene.h"

namespace shadecheck::render {

class RayTracer;

// povray: POV-Ray's finish (povray_integrator.h); direct: the objects' materials under the
// scene's lights (direct_integrator.h). The furnace integrator has its own entry point.
enum class Integrator { Povray, Direct };

struct RenderOptions {
    Integrator integrator = Integrator::Povray;
    int width = 0, height = 0;  // 0: the scene's size
    int tileSize = 16;
    // povray integrator: run the path compiled for the scene's features (scene_features.h)
    // instead of the general one. Both give the same image.
    bool specialise = true;
    // povray integrator: the lecture's distant light and viewer approximation (constant H).
    bool distantApproximation = false;
};

// Builds the scene's ray tracer (Embree BVH) and renders.
Image renderScene(const Scene& scene, const RenderOptions& options = {});

// Renders with a tracer already built for `scene`, so the BVH build is not part of the call (the
// benchmarks time build and trace apart).
Image renderScene(const Scene& scene, const RayTracer& tracer, const RenderOptions& options = {});

}  // namespace shadecheck::render
