// The renderer's `povray` integrator and the `PovrayFinish` BRDF the validators judge are one
// formula: for a single light, the integrator's radiance equals f·cosθi·Li, on every finish of
// every reference scene, on both the general path and the one compiled for the scene's features.
//
// The geometry makes the world frame the shading frame: a plane z = 0 (normal exactly +z) lit by
// a parallel light, seen along −wo. Then the integrator and `eval` read the same wi and wo, and
// their only difference is rounding: eval divides by cosθi (a reciprocal and a product) and the
// test multiplies back by cosθi and by Li, four roundings, against the integrator's one product
// by Li. Each is within u = 2⁻⁵³ relative, and u·|x| < 1 ulp(x), so the two agree within 5 ulp.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <numbers>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "models/povray_finish.h"
#include "render/lights.h"
#include "render/povray_integrator.h"
#include "render/ray_tracer.h"
#include "render/scene.h"
#include "render/scene_features.h"

namespace shadecheck::render {
namespace {

constexpr std::int64_t kUlpBound = 5;  // the derivation is at the top of the file
const Rgbd kLightColor{1.0, 0.5, 0.25};  // unequal channels, so a mixed-up channel shows

std::int64_t ulpDistance(double a, double b) {
    if (a == b) return 0;  // also +0 against −0
    if (!(a > 0.0) || !(b > 0.0)) return INT64_MAX;  // the radiance is never negative or NaN
    return std::abs(std::bit_cast<std::int64_t>(a) - std::bit_cast<std::int64_t>(b));
}

Vec3d direction(double thetaDegrees, double phiDegrees) {
    const double theta = thetaDegrees * std::numbers::pi / 180.0;
    const double phi = phiDegrees * std::numbers::pi / 180.0;
    return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Head-on to grazing, the mirror configuration (Δφ = 180°) included, and lights below the horizon.
std::vector<std::pair<Vec3d, Vec3d>> directionPairs() {
    const double thetas[] = {0.0, 15.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0, 89.9};
    const double phiDifferences[] = {0.0, 30.0, 90.0, 150.0, 175.0, 180.0};
    std::vector<std::pair<Vec3d, Vec3d>> pairs;
    for (double thetaO : thetas)
        for (double thetaI : thetas)
            for (double dPhi : phiDifferences) pairs.push_back({direction(thetaI, 20.0 + dPhi), direction(thetaO, 20.0)});
    for (double thetaO : thetas) pairs.push_back({direction(120.0, 200.0), direction(thetaO, 20.0)});
    return pairs;
}

// The finish as a user of the model states it: through its parameters, not the renderer's struct.
PovrayFinish<double> modelOf(const Object& object, bool highlights) {
    const Finish& f = object.finish;
    return PovrayFinish<double>::fromParameters(ParameterSet{}
                                                    .set("pigment", object.pigment)
                                                    .set("diffuse", f.diffuse)
                                                    .set("brilliance", f.brilliance)
                                                    .set("phong", highlights ? f.phong : 0.0)
                                                    .set("phong_size", f.phongSize)
                                                    .set("specular", highlights ? f.specular : 0.0)
                                                    .set("roughness", f.roughness)
                                                    .set("metallic", f.metallic));
}

// One plane z = 0 and one parallel light; the finish and the light are set per case.
Scene litPlane() {
    Scene scene;
    Object plane;
    plane.shape = ShapeType::Plane;
    plane.normal = {0.0, 0.0, 1.0};
    plane.distance = 0.0;
    scene.objects.push_back(plane);
    Light light;
    light.type = LightType::Parallel;
    light.color = kLightColor;
    scene.lights.push_back(light);
    return scene;
}

// Every distinct (pigment, per-light finish) of the reference scenes, named by scene and object.
struct NamedFinish {
    std::string name;
    Object object;
};

std::vector<NamedFinish> referenceFinishes() {
    std::vector<NamedFinish> finishes;
    std::set<std::tuple<double, double, double, double, double, double, double, double, double, double>> seen;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(SHADECHECK_REFERENCES_DIR))
        if (std::filesystem::is_regular_file(entry.path() / "scene.json")) files.push_back(entry.path() / "scene.json");
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
        const Scene scene = loadScene(file);
        for (std::size_t k = 0; k < scene.objects.size(); ++k) {
            const Object& o = scene.objects[k];
            const Finish& f = o.finish;
            if (!seen.insert({o.pigment.r, o.pigment.g, o.pigment.b, f.diffuse, f.brilliance, f.phong, f.phongSize,
                              f.specular, f.roughness, f.metallic})
                     .second)
                continue;
            finishes.push_back({file.parent_path().filename().string() + " object " + std::to_string(k), o});
        }
    }
    return finishes;
}

// Renders every direction pair with `finish` on the plane and compares with the model.
void expectAgreement(const NamedFinish& finish, bool shadowless) {
    Scene scene = litPlane();
    Object& plane = scene.objects[0];
    plane.pigment = finish.object.pigment;
    plane.finish = finish.object.finish;
    plane.finish.ambient = Rgbd(0.0);  // the ambient, emission and reflection terms are not f
    plane.finish.emission = Rgbd(0.0);
    plane.finish.reflection = Reflection{};
    scene.lights[0].shadowless = shadowless;
    const RayTracer tracer(scene);
    const PovrayIntegrator integrator(scene, tracer);
    const PovrayPath featurePath = povrayPathFor(sceneFeatures(scene));
    const PovrayFinish<double> model = modelOf(plane, !shadowless);  // fill lights give no highlights
    int compared = 0;
    for (const auto& [wiWanted, wo] : directionPairs()) {
        scene.lights[0].position = 10.0 * wiWanted;
        scene.lights[0].pointAt = {0.0, 0.0, 0.0};
        const Vec3d wi = sampleUnattenuatedLight(scene.lights[0], {}).toLight;  // what the integrator reads
        const Vec3d hitPoint{0.25, 0.125, 0.0};
        const Ray ray{hitPoint + 5.0 * wo, -wo};
        const Rgbd expected = model.eval(wi, wo) * wi.z * kLightColor;
        for (const auto& [path, pathName] : {std::pair{PovrayPath(&PovrayIntegrator::trace), "general path"},
                                              std::pair{featurePath, "feature path"}}) {
            const Rgbd got = (integrator.*path)(ray, 0, 1.0);
            for (int c = 0; c < 3; ++c) {
                EXPECT_LE(ulpDistance(got[c], expected[c]), kUlpBound)
                    << finish.name << (shadowless ? " (shadowless light)" : "") << ", " << pathName << ", channel "
                    << c << ": integrator " << got[c] << ", f cos Li " << expected[c] << " at wi (" << wi.x << ", "
                    << wi.y << ", " << wi.z << "), wo (" << wo.x << ", " << wo.y << ", " << wo.z << ")";
            }
            ++compared;
        }
    }
    EXPECT_EQ(compared, 2 * int(directionPairs().size()));
}

TEST(PovrayFinishAgreement, TheIntegratorsRadianceIsTheBrdfTimesCosineTimesLightOnEveryReferenceFinish) {
    const std::vector<NamedFinish> finishes = referenceFinishes();
    // The references hold the default finish, brilliance, phong, specular and metallic ones.
    ASSERT_GE(finishes.size(), 10u);
    bool sawPhong = false, sawSpecular = false, sawMetallic = false, sawBrilliance = false;
    for (const NamedFinish& f : finishes) {
        sawPhong |= f.object.finish.phong > 0.0;
        sawSpecular |= f.object.finish.specular > 0.0;
        sawMetallic |= f.object.finish.metallic > 0.0;
        sawBrilliance |= f.object.finish.brilliance != 1.0;
        expectAgreement(f, false);
    }
    EXPECT_TRUE(sawPhong && sawSpecular && sawMetallic && sawBrilliance);
}

TEST(PovrayFinishAgreement, AShadowlessLightGivesTheDiffuseTermAlone) {
    for (const NamedFinish& f : referenceFinishes())
        if (f.object.finish.phong > 0.0 || f.object.finish.specular > 0.0) expectAgreement(f, true);
}

}  // namespace
}  // namespace shadecheck::render
