#include "render/renderer.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>

#include <array>
#include <optional>

#include "render/camera.h"
#include "render/direct_integrator.h"
#include "render/povray_integrator.h"
#include "render/primary_rays.h"
#include "render/ray_tracer.h"
#include "render/scene_features.h"

namespace shadecheck::render {

namespace {

// One pixel's colour as the image stores it, rounded to float.
void storePixel(float* target, const Rgbd& c) {
    target[0] = float(c.r);
    target[1] = float(c.g);
    target[2] = float(c.b);
}

// A packet's colours into its block of the image, rounded to float, a row of the block at a time
// (kPacketSide pixels side by side in both): the pixel index is computed once per row, not per
// pixel.
void storeBlock(Image& image, int x0, int y0, std::uint32_t active, const std::array<Rgbd, kPacketSize>& colors) {
    constexpr std::uint32_t kRow = (1u << kPacketSide) - 1u;
    for (int row = 0; row < kPacketSide; ++row) {
        const std::uint32_t lanes = (active >> (row * kPacketSide)) & kRow;
        if (!lanes) continue;
        const Rgbd* source = &colors[std::size_t(row * kPacketSide)];
        float* target = image.at(x0, y0 + row);
        for (int k = 0; k < kPacketSide; ++k)
            if ((lanes >> k) & 1u) storePixel(target + 3 * k, source[k]);
    }
}

}  // namespace

Image renderScene(const Scene& scene, const RenderOptions& options) {
    const RayTracer tracer(scene);
    return renderScene(scene, tracer, options);
}

Image renderScene(const Scene& scene, const RayTracer& tracer, const RenderOptions& options) {
    const int width = options.width > 0 ? options.width : scene.width;
    const int height = options.height > 0 ? options.height : scene.height;
    const Camera camera = makeCamera(scene.camera, width, height);
    const PovrayIntegrator povray(scene, tracer, {options.distantApproximation});
    std::optional<DirectIntegrator> direct;
    if (options.integrator == Integrator::Direct) direct.emplace(scene, tracer);
    const unsigned features = options.specialise ? sceneFeatures(scene) : kAllFeatures;
    Image image = Image::uninitialised(width, height);  // both paths below write every pixel once
    const std::size_t tile = static_cast<std::size_t>(options.tileSize);
    if (direct) {
        tbb::parallel_for(
            tbb::blocked_range2d<int>(0, height, tile, 0, width, tile), [&](const tbb::blocked_range2d<int>& r) {
                for (int y = r.rows().begin(); y < r.rows().end(); ++y)
                    for (int x = r.cols().begin(); x < r.cols().end(); ++x)
                        storePixel(image.at(x, y), direct->trace(camera.primaryRay(x, y)));
            });
        return image;
    }
    // povray: blocks of kPacketSide × kPacketSide pixels traced as one packet of primary rays.
    const PovrayPacketPath path = povrayPacketPathFor(features);
    const PrimaryRayKernels& primaryRays = primaryRayKernelsFor(tracer.isa());
    tbb::parallel_for(
        tbb::blocked_range2d<int>(0, height, tile, 0, width, tile), [&](const tbb::blocked_range2d<int>& r) {
            RayPacket packet;
            PovrayIntegrator::PacketScratch scratch;
            std::array<Rgbd, kPacketSize> colors;
            for (int y0 = r.rows().begin(); y0 < r.rows().end(); y0 += kPacketSide) {
                for (int x0 = r.cols().begin(); x0 < r.cols().end(); x0 += kPacketSide) {
                    primaryRays.block(camera, x0, y0, packet);
                    packet.active = 0;
                    for (int k = 0; k < kPacketSize; ++k) {
                        const int x = x0 + k % kPacketSide, y = y0 + k / kPacketSide;
                        if (x < r.cols().end() && y < r.rows().end()) packet.active |= 1u << k;
                    }
                    (povray.*path)(packet, scratch, colors);
                    storeBlock(image, x0, y0, packet.active, colors);
                }
            }
        });
    return image;
}

}  // namespace shadecheck::render
