// The packet paths against the single-ray ones: RayTracer's 16-ray intersect/occluded queries give
// each lane what the one-ray query gives, and the renderer (packets of primary and shadow rays)
// gives every reference scene the image of the per-pixel general path. CTest runs these once per
// instruction set (SHADECHECK_ISA): below AVX-512 Embree splits each packet into 8- or 4-wide
// ones, which call the user geometry with the rays in other lanes than the packet's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "models/isa_test_support.h"
#include "render/camera.h"
#include "render/povray_integrator.h"
#include "render/primary_rays.h"
#include "render/ray_tracer.h"
#include "render/reference_scenes.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace shadecheck::render {
namespace {

// Every kind of shape: a sphere and a box (user geometry), a plane (tested beside the BVH), a smooth
// and a flat mesh (Embree triangles refined in double), one object casting no shadow.
const char* kMixedScene = R"({
  "image": {"width": 8, "height": 8},
  "camera": {"location": [0, 2, -6], "look_at": [0, 0.5, 0]},
  "lights": [{"position": [-3, 6, -4]}],
  "objects": [
    {"type": "plane", "normal": [0, 1, 0], "distance": 0, "pigment": 0.8},
    {"type": "sphere", "center": [-1.5, 1, 0], "radius": 0.8, "pigment": 0.5},
    {"type": "box", "corner1": [0.5, 0, -0.5], "corner2": [1.5, 1, 0.5], "pigment": 0.5, "no_shadow": true},
    {"type": "mesh", "generator": {"type": "cube_sphere", "center": [0, 1.2, 1.5], "radius": 0.7, "subdivisions": 12},
     "smooth": true, "pigment": 0.5},
    {"type": "mesh", "vertices": [[-2.5, 0, 1.5], [-1.3, 0, 1.5], [-1.3, 0, 2.7], [-2.5, 0, 2.7], [-1.9, 1.2, 2.1]],
     "triangles": [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]], "pigment": 0.7}
  ]
})";

// Every analytic shape and no mesh: a RayTracer tests them as a shape list, no BVH.
const char* kAnalyticScene = R"({
  "image": {"width": 8, "height": 8},
  "camera": {"location": [0, 2, -6], "look_at": [0, 0.5, 0]},
  "lights": [{"position": [-3, 6, -4]}],
  "objects": [
    {"type": "plane", "normal": [0, 1, 0], "distance": 0, "pigment": 0.8},
    {"type": "plane", "normal": [0.3, 0, -1], "distance": 5, "pigment": 0.8, "no_shadow": true},
    {"type": "sphere", "center": [-1.5, 1, 0], "radius": 0.8, "pigment": 0.5},
    {"type": "sphere", "center": [0.2, 1.2, 1.5], "radius": 0.7, "pigment": 0.5, "no_shadow": true},
    {"type": "box", "corner1": [0.5, 0, -0.5], "corner2": [1.5, 1, 0.5], "pigment": 0.5},
    {"type": "box", "corner1": [-0.5, 2, 1], "corner2": [0.5, 2.5, -1], "pigment": 0.5, "no_shadow": true}
  ]
})";

// Rays from points around the scene toward points inside it: many hit each shape, some miss.
std::vector<Ray> randomRays(std::size_t count, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> around(-4.0, 4.0), inside(-2.0, 2.0), height(0.0, 2.5);
    std::vector<Ray> rays;
    for (std::size_t k = 0; k < count; ++k) {
        const Vec3d from{around(rng), height(rng) + 0.5, around(rng) - 2.0};
        const Vec3d to{inside(rng), height(rng), inside(rng)};
        rays.push_back({from, normalize(to - from)});
    }
    return rays;
}

class Packets : public shadecheck::testing::UnderSelectedIsa {};

// The ISA asked for is the one Embree runs: 16-wide packets natively only with AVX-512.
TEST_F(Packets, EmbreeRunsTheSelectedInstructionSet) {
    const Scene scene = parseScene(kMixedScene, "mixed.json", ".");
    const RayTracer tracer(scene);
    EXPECT_EQ(tracer.isa(), selectedIsa());
    EXPECT_EQ(tracer.nativePacketWidth(), tracer.isa() == Isa::Avx512 ? 16 : tracer.isa() >= Isa::Avx ? 8 : 4)
        << isaName(tracer.isa());
}

// Each lane of a block of primary rays is Camera::primaryRay's ray to the bit, for a perspective
// and an orthographic camera on image sides that are not powers of two (the reciprocals round).
TEST_F(Packets, PrimaryRayBlocksAreThePixelsRays) {
    const PrimaryRayKernels& kernels = primaryRayKernelsFor(selectedIsa());
    for (const char* type : {"perspective", "orthographic"}) {
        CameraSpec spec;
        spec.type = std::string(type) == "orthographic" ? CameraType::Orthographic : CameraType::Perspective;
        spec.location = {0.3, 2, -6};
        spec.lookAt = Vec3d{0.1, 0.5, 0};
        const Camera camera = makeCamera(spec, 97, 61);
        RayPacket packet;
        for (int y0 = 0; y0 < 61; y0 += kPacketSide) {
            for (int x0 = 0; x0 < 97; x0 += kPacketSide) {
                kernels.block(camera, x0, y0, packet);
                for (int k = 0; k < kPacketSize; ++k) {
                    const Ray expected = camera.primaryRay(x0 + k % kPacketSide, y0 + k / kPacketSide);
                    const Ray lane = packet.ray(k);
                    ASSERT_EQ(lane.origin.x, expected.origin.x) << type << " " << x0 << "," << y0 << " lane " << k;
                    ASSERT_EQ(lane.origin.y, expected.origin.y) << type << " " << x0 << "," << y0 << " lane " << k;
                    ASSERT_EQ(lane.origin.z, expected.origin.z) << type << " " << x0 << "," << y0 << " lane " << k;
                    ASSERT_EQ(lane.direction.x, expected.direction.x)
                        << type << " " << x0 << "," << y0 << " lane " << k;
                    ASSERT_EQ(lane.direction.y, expected.direction.y)
                        << type << " " << x0 << "," << y0 << " lane " << k;
                    ASSERT_EQ(lane.direction.z, expected.direction.z)
                        << type << " " << x0 << "," << y0 << " lane " << k;
                }
            }
        }
    }
}

// The scenes whose packets are checked: Embree's (kMixedScene has a mesh) and the shape list's.
class PacketQueries : public shadecheck::testing::UnderSelectedIsa,
                      public ::testing::WithParamInterface<const char*> {};

TEST_P(PacketQueries, EveryLaneGetsTheSingleRayHit) {
    const Scene scene = parseScene(GetParam(), "scene.json", ".");
    const RayTracer tracer(scene);
    const std::vector<Ray> rays = randomRays(16 * 200, 7);
    int hits = 0;
    for (std::size_t first = 0; first < rays.size(); first += kPacketSize) {
        RayPacket packet;
        // Leave one lane out of every other packet: inactive lanes must get no hit.
        packet.active = (first / kPacketSize) % 2 ? 0xffffu : 0xfffeu;
        for (int k = 0; k < kPacketSize; ++k) packet.set(k, rays[first + k]);
        PacketHits packed;
        tracer.intersect(packet, 1e-4, packed);
        for (int k = 0; k < kPacketSize; ++k) {
            if (!((packet.active >> k) & 1u)) {
                EXPECT_FALSE(packed.hit(k));
                continue;
            }
            const auto single = tracer.intersect(rays[first + k], 1e-4);
            ASSERT_EQ(single.has_value(), packed.hit(k)) << "ray " << first + k;
            if (!single) continue;
            ++hits;
            // The same shape gives the same double-precision root and normal: Embree's float t only
            // selects the shape (and the triangle, whose hit is then recomputed in double).
            const Hit lane = packed.at(k);
            EXPECT_EQ(single->object, lane.object) << "ray " << first + k;
            EXPECT_EQ(single->t, lane.t) << "ray " << first + k;
            EXPECT_EQ(single->normal.x, lane.normal.x) << "ray " << first + k;
            EXPECT_EQ(single->normal.y, lane.normal.y) << "ray " << first + k;
            EXPECT_EQ(single->normal.z, lane.normal.z) << "ray " << first + k;
        }
    }
    EXPECT_GT(hits, 16 * 100);  // the rays do reach the shapes
}

TEST_P(PacketQueries, EveryLaneGetsTheSingleRayOcclusion) {
    const Scene scene = parseScene(GetParam(), "scene.json", ".");
    const RayTracer tracer(scene);
    const std::vector<Ray> rays = randomRays(16 * 200, 11);
    std::uniform_real_distribution<double> length(0.5, 8.0);
    std::mt19937 rng(3);
    int blocked = 0;
    for (std::size_t first = 0; first < rays.size(); first += kPacketSize) {
        RayPacket packet;
        packet.active = 0x7fffu;  // lane 15 inactive
        for (int k = 0; k < kPacketSize; ++k) {
            packet.set(k, rays[first + k]);
            packet.tMax[k] = k == 3 ? 1e-3 : length(rng);  // lane 3: an empty window
        }
        const std::uint32_t packed = tracer.occluded(packet, 1e-3);
        EXPECT_EQ(packed & ~packet.active, 0u);
        for (int k = 0; k < kPacketSize; ++k) {
            if (!((packet.active >> k) & 1u)) continue;
            const bool single = tracer.occluded(rays[first + k], 1e-3, packet.tMax[k]);
            EXPECT_EQ(single, bool((packed >> k) & 1u)) << "ray " << first + k;
            blocked += single;
        }
    }
    EXPECT_GT(blocked, 100);
    EXPECT_LT(blocked, 16 * 190);
}

INSTANTIATE_TEST_SUITE_P(EmbreeAndShapeList, PacketQueries, ::testing::Values(kMixedScene, kAnalyticScene),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                             return param.index == 0 ? std::string("Embree") : std::string("ShapeList");
                         });

// An axis-aligned cube of triangles whose faces are the scene's bounds, at corners that floats
// round: every ray that hits it meets its box on the box's surface.
const char* kBoundsCubeScene = R"({
  "image": {"width": 8, "height": 8},
  "camera": {"location": [0, 2, -6], "look_at": [0, 0.5, 0]},
  "lights": [{"position": [-3, 6, -4]}],
  "objects": [
    {"type": "mesh", "pigment": 0.5,
     "vertices": [[-1.3, 0.1, -0.7], [0.9, 0.1, -0.7], [0.9, 2.3, -0.7], [-1.3, 2.3, -0.7],
                  [-1.3, 0.1, 1.1], [0.9, 0.1, 1.1], [0.9, 2.3, 1.1], [-1.3, 2.3, 1.1]],
     "triangles": [[0, 1, 2], [0, 2, 3], [4, 6, 5], [4, 7, 6], [0, 4, 5], [0, 5, 1],
                   [3, 2, 6], [3, 6, 7], [0, 3, 7], [0, 7, 4], [1, 5, 6], [1, 6, 2]]}
  ]
})";

// Rays aimed at points of the cube's face planes, on the faces and up to a tenth of a side beyond
// their edges, a fifth of them on an edge or a corner, from 1 to
// 10⁵ away, most at grazing angles down to 10⁻⁶ rad from the face; `window` is each one's
// distance to its aim point.
double& component(Vec3d& v, int axis) { return axis == 0 ? v.x : axis == 1 ? v.y : v.z; }

std::vector<Ray> raysAtTheCubesSurface(std::size_t count, unsigned seed, std::vector<double>& window) {
    Vec3d lower{double(-1.3f), double(0.1f), double(-0.7f)}, upper{double(0.9f), double(2.3f), double(1.1f)};
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0), around(-0.1, 1.1), signed_(-1.0, 1.0);
    std::vector<Ray> rays;
    for (std::size_t k = 0; k < count; ++k) {
        const int axis = int(k % 3), side = int(k / 3 % 2);
        double u = around(rng), v = around(rng);                  // a tenth of the face's side beyond its edges
        if (k % 5 == 0) u = std::round(std::clamp(u, 0.0, 1.0));  // an edge, or with v a corner
        if (k % 10 == 0) v = std::round(std::clamp(v, 0.0, 1.0));
        Vec3d aim, normal{}, tangent{};
        for (int a = 0; a < 3; ++a) {
            const double f = a == axis ? double(side) : a == (axis + 1) % 3 ? u : v;
            component(aim, a) = component(lower, a) + f * (component(upper, a) - component(lower, a));
        }
        component(normal, axis) = side ? 1.0 : -1.0;
        component(tangent, (axis + 1) % 3) = signed_(rng);
        component(tangent, (axis + 2) % 3) = signed_(rng);
        const double grazing = std::pow(10.0, -6.0 * unit(rng));
        const Vec3d toward = normalize(normalize(tangent) * std::cos(grazing) - normal * std::sin(grazing));
        const double distance = std::pow(10.0, 5.0 * unit(rng));
        rays.push_back({aim - toward * distance, toward});
        window.push_back(distance);
    }
    return rays;
}

// The scene-box cull drops only lanes Embree finds nothing for: on rays that meet the box on its
// surface (the cube's faces, edges and corners, at grazing angles, from far away), every lane
// Embree hits or finds blocked in an uncut packet is left on in the cut one. Shadow windows end
// a hair (10⁻⁶ relative) beyond the aim point, where the box's surface is.
TEST_F(Packets, TheSceneBoxCutsNoLaneEmbreeHits) {
    const Scene scene = parseScene(kBoundsCubeScene, "cube.json", ".");
    const RayTracer tracer(scene);
    const RTCScene triangles = tracer.triangleScene();
    ASSERT_NE(triangles, nullptr);
    const std::optional<SceneBox> box = sceneBox(triangles);
    ASSERT_TRUE(box.has_value());
    std::vector<double> window;
    const std::vector<Ray> rays = raysAtTheCubesSurface(16 * 2000, 13, window);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    int hits = 0, blocked = 0, cut = 0;
    for (std::size_t first = 0; first < rays.size(); first += kPacketSize) {
        RayPacket packet;
        packet.active = 0xffffu;
        for (int k = 0; k < kPacketSize; ++k) {
            packet.set(k, rays[first + k]);
            packet.tMax[k] = window[first + k] * (1.0 + 1e-6);
        }
        alignas(64) int valid[kPacketSize], cutValid[kPacketSize];
        alignas(64) RTCRayHit16 rayhit, cutRayhit;
        LaneDoubles tMax;
        PacketHits noPlanes;
        noPlanes.object.fill(-1);
        setPrimaryLanes(rayhit, valid, packet, 1e-4, noPlanes, tMax, nullptr);
        const std::uint32_t kept = setPrimaryLanes(cutRayhit, cutValid, packet, 1e-4, noPlanes, tMax, &*box);
        rtcIntersect16(valid, triangles, &context, &rayhit);
        alignas(64) RTCRay16 shadow, cutShadow;
        setShadowLanes(shadow, valid, packet, packet.active, 1e-4, nullptr);
        const std::uint32_t keptShadow = setShadowLanes(cutShadow, cutValid, packet, packet.active, 1e-4, &*box);
        rtcOccluded16(valid, triangles, &context, &shadow);
        for (int k = 0; k < kPacketSize; ++k) {
            const bool hit = rayhit.hit.geomID[k] != RTC_INVALID_GEOMETRY_ID, occluded = shadow.tfar[k] == -INFINITY;
            hits += hit;
            blocked += occluded;
            cut += !((kept >> k) & 1u);
            EXPECT_TRUE(!hit || ((kept >> k) & 1u)) << "ray " << first + k << ": hit at t = " << rayhit.ray.tfar[k];
            EXPECT_TRUE(!occluded || ((keptShadow >> k) & 1u)) << "shadow ray " << first + k;
        }
    }
    // Most rays aimed at a face hit it, and some of those aimed beside it miss the box.
    EXPECT_GT(hits, 16 * 500);
    EXPECT_GT(blocked, 16 * 500);
    EXPECT_GT(cut, 1000);
}

TEST_F(Packets, AnAnalyticSceneIsAShapeListAndAMeshSceneIsInEmbree) {
    EXPECT_TRUE(RayTracer(parseScene(kAnalyticScene, "analytic.json", ".")).usesShapeList());
    EXPECT_FALSE(
        RayTracer(parseScene(kAnalyticScene, "analytic.json", "."), selectedIsa(), Acceleration::Bvh).usesShapeList());
    EXPECT_FALSE(RayTracer(parseScene(kMixedScene, "mixed.json", ".")).usesShapeList());
}

// The shape list evaluates the formulas Embree's user geometry calls back, so both give the same
// hits to the bit; only which of two shapes at exactly the same root wins could differ (the list
// takes them in a fixed order, Embree in its traversal's), which random rays never meet.
TEST_F(Packets, TheShapeListGivesEmbreesHits) {
    const Scene scene = parseScene(kAnalyticScene, "analytic.json", ".");
    const RayTracer list(scene), bvh(scene, selectedIsa(), Acceleration::Bvh);
    ASSERT_TRUE(list.usesShapeList());
    const std::vector<Ray> rays = randomRays(4000, 5);
    int hits = 0, blocked = 0;
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> length(0.5, 8.0);
    for (std::size_t k = 0; k < rays.size(); ++k) {
        const auto a = list.intersect(rays[k], 1e-4), b = bvh.intersect(rays[k], 1e-4);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << k;
        if (a) {
            ++hits;
            EXPECT_EQ(a->object, b->object) << "ray " << k;
            EXPECT_EQ(a->t, b->t) << "ray " << k;
            EXPECT_EQ(a->normal.x, b->normal.x) << "ray " << k;
            EXPECT_EQ(a->normal.y, b->normal.y) << "ray " << k;
            EXPECT_EQ(a->normal.z, b->normal.z) << "ray " << k;
        }
        const double tMax = length(rng);
        const bool occluded = list.occluded(rays[k], 1e-3, tMax);
        EXPECT_EQ(occluded, bvh.occluded(rays[k], 1e-3, tMax)) << "ray " << k;
        blocked += occluded;
    }
    EXPECT_GT(hits, 2000);
    EXPECT_GT(blocked, 200);
    EXPECT_LT(blocked, 3800);
}

// The largest difference between the renderer's packet path and the one-ray general path
// (PovrayIntegrator::trace), each pixel's double colour rounded to float as the image stores it.
double worstDifferenceFromTheOneRayPath(const Scene& scene, const RayTracer& tracer, DistantApproximation distant) {
    const Image packed = renderScene(scene, tracer, {.distantApproximation = distant.enabled});
    const PovrayIntegrator povray(scene, tracer, distant);
    const Camera camera = makeCamera(scene.camera, scene.width, scene.height);
    double worst = 0.0;
    for (int y = 0; y < scene.height; ++y) {
        for (int x = 0; x < scene.width; ++x) {
            const Rgbd c = povray.trace(camera.primaryRay(x, y), 0, 1.0);
            const float* p = packed.at(x, y);
            worst = std::max({worst, std::abs(double(float(c.r)) - p[0]), std::abs(double(float(c.g)) - p[1]),
                              std::abs(double(float(c.b)) - p[2])});
        }
    }
    return worst;
}

// Both paths evaluate the same double formulas in the same order on the same hits, except that
// the packets' direct light takes pow and acos from xsimd (a few double ulps from libm's), and at
// a shared mesh edge the float packet and one-ray kernels may pick different triangles, whose
// double hits agree to a few double ulps. Either can round the float image one float step apart:
// one float ulp at the brightest reference values (< 8) is 2^-20 ≈ 9.5e-7, so 1e-6 absolute, far
// below the references' 1e-3. (Measured: every reference scene agrees to the bit on every ISA.)
constexpr double kOneFloatStep = 1e-6;

TEST_F(Packets, RendererMatchesTheOneRayGeneralPathOnEveryReferenceScene) {
    for (const std::string& name : testing::referenceSceneNames()) {
        const Scene scene = loadScene(std::filesystem::path(SHADECHECK_REFERENCES_DIR) / name / "scene.json");
        const RayTracer tracer(scene);
        EXPECT_LE(worstDifferenceFromTheOneRayPath(scene, tracer, {}), kOneFloatStep) << name;
        if (tracer.usesShapeList()) {
            // The shape list's image is Embree's, to the bit.
            const RayTracer bvh(scene, selectedIsa(), Acceleration::Bvh);
            const Image listed = renderScene(scene, tracer), embree = renderScene(scene, bvh);
            std::size_t differing = 0;
            for (std::size_t i = 0; i < listed.pixels.size(); ++i) differing += listed.pixels[i] != embree.pixels[i];
            EXPECT_EQ(differing, 0u) << name << ": channels that differ from Embree's render";
        }
    }
}

// Every kind of light the packets' direct light handles, on finishes with every term: a point
// light, a parallel one, a shadowless fill light (no highlights), a black one (skipped), seen by
// brilliance, phong, specular and metallic finishes, one object casting no shadow; with the
// distant approximation's constant half vectors and without.
const char* kEveryLightScene = R"({
  "image": {"width": 48, "height": 32},
  "camera": {"location": [0, 2, -6], "look_at": [0, 0.5, 0]},
  "lights": [
    {"position": [-3, 6, -4], "color": [1, 0.9, 0.8]},
    {"type": "parallel", "position": [5, 5, -2], "point_at": [0, 0, 0], "color": 0.4},
    {"position": [2, 1, -5], "color": [0.3, 0.3, 0.5], "shadowless": true},
    {"position": [0, 8, 0], "color": 0}
  ],
  "objects": [
    {"type": "plane", "normal": [0, 1, 0], "distance": 0, "pigment": 0.8, "finish": {"brilliance": 2}},
    {"type": "sphere", "center": [-1.5, 1, 0], "radius": 0.8, "pigment": [0.9, 0.7, 0.1],
     "finish": {"phong": 0.9, "phong_size": 80, "metallic": 0.7}},
    {"type": "sphere", "center": [0.2, 0.7, 1.5], "radius": 0.7, "pigment": [0.2, 0.9, 0.6], "no_shadow": true,
     "finish": {"specular": 0.8, "roughness": 0.02, "brilliance": 3}},
    {"type": "box", "corner1": [0.5, 0, -0.5], "corner2": [1.5, 1, 0.5], "pigment": [0.5, 0.4, 0.9],
     "finish": {"specular": 1, "metallic": 1, "diffuse": 0.4}}
  ]
})";

TEST_F(Packets, RendererMatchesTheOneRayGeneralPathForEveryLightAndFinish) {
    const Scene scene = parseScene(kEveryLightScene, "lights.json", ".");
    for (Acceleration acceleration : {Acceleration::Automatic, Acceleration::Bvh}) {
        const RayTracer tracer(scene, selectedIsa(), acceleration);
        for (bool distant : {false, true})
            EXPECT_LE(worstDifferenceFromTheOneRayPath(scene, tracer, {distant}), kOneFloatStep)
                << (tracer.usesShapeList() ? "shape list" : "Embree") << (distant ? ", distant approximation" : "");
    }
}

}  // namespace
}  // namespace shadecheck::render
