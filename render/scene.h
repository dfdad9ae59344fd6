// The scene: camera, lights, objects and settings, fully parsed from a JSON scene file (the single
// source of truth; docs/scene-format.md documents every key). POV-Ray's names and defaults.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "models/parameters.h"
#include "models/rgb.h"
#include "models/vec.h"
#include "render/mesh.h"

namespace shadecheck::render {

using Vec3d = Vec3<double>;
using Rgbd = Rgb<double>;

// Bad scene input. The message names the file, the JSON path and the problem.
class SceneError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// Limits checked before anything is allocated: an image side in pixels (8192² pixels of float
// RGB are 768 MiB), and a scene file's size (inline meshes included; big meshes belong in files).
inline constexpr int kMaxImageSide = 8192;
inline constexpr std::uintmax_t kMaxSceneFileBytes = 64ull << 20;

enum class CameraType { Perspective, Orthographic };

// The camera modifiers as written; POV-Ray applies them in a fixed order and some only when given
// (povray-3.7-shading.md §1.2), so "not given" is kept distinct from "given the default".
// Unlike POV-Ray (right = 1.33 x), `right` defaults to (width/height) x and `up` to y, and both
// are always written to the .pov file, so for POV-Ray they always count as given.
struct CameraSpec {
    CameraType type = CameraType::Perspective;
    Vec3d location{0, 0, 0};
    std::optional<Vec3d> lookAt;
    Vec3d right{4.0 / 3.0, 0, 0};
    Vec3d up{0, 1, 0};
    std::optional<Vec3d> direction;
    std::optional<Vec3d> sky;
    std::optional<double> angle;  // horizontal field of view in degrees, (0, 180)
};

enum class LightType { Point, Parallel, Spot };

struct Light {
    LightType type = LightType::Point;
    Vec3d position{0, 0, 0};
    Rgbd color{1.0};
    Vec3d pointAt{0, 0, 1};  // parallel and spot lights
    double radius = 30.0;    // spot: full-intensity cone half angle, degrees
    double falloff = 45.0;   // spot: zero-intensity cone half angle, degrees
    double tightness = 0.0;  // spot: cos^tightness
    double fadeDistance = 0.0;
    double fadePower = 0.0;
    bool shadowless = false;
};

// POV-Ray's reflection{} block (§4.1): min/max colours, fresnel, falloff, exponent, metallic.
struct Reflection {
    Rgbd min{0.0};
    Rgbd max{0.0};
    bool fresnel = false;
    double falloff = 1.0;
    double exponent = 1.0;
    double metallic = 0.0;

    bool enabled() const { return maxChannel(min) > 0.0 || maxChannel(max) > 0.0; }
};

// POV-Ray's classic finish with its defaults (§2.5). Albedo forms are resolved by the parser.
struct Finish {
    Rgbd ambient{0.1};
    Rgbd emission{0.0};
    double diffuse = 0.6;
    double brilliance = 1.0;
    double phong = 0.0;
    double phongSize = 40.0;
    double specular = 0.0;
    double roughness = 0.05;  // the specular exponent is 1/roughness
    double metallic = 0.0;
    Reflection reflection;
    double ior = 1.0;  // interior{ior}: only fresnel reflection uses it
};

// A shadecheck model as an object's material, for the direct and furnace integrators.
struct MaterialSpec {
    std::string model;
    ParameterSet parameters;  // complete and validated against the model's schema
};

enum class ShapeType { Sphere, Plane, Box, Mesh };

struct Object {
    ShapeType shape = ShapeType::Sphere;
    Vec3d center{0, 0, 0};  // sphere
    double radius = 1.0;    // sphere
    Vec3d normal{0, 1, 0};  // plane, normalised by the parser (POV-Ray normalises too)
    double distance = 0.0;  // plane: normal·P = distance along the normalised normal
    Vec3d corner1{-1, -1, -1}, corner2{1, 1, 1};  // box
    std::shared_ptr<const Mesh> mesh;
    Rgbd pigment{0.0};  // POV-Ray's default texture is black
    Finish finish;
    std::optional<MaterialSpec> material;
    bool noShadow = false;
};

struct GlobalSettings {
    Rgbd ambientLight{1.0};
    Rgbd background{0.0};
    int maxTraceLevel = 5;  // [1, 256]
    double adcBailout = 1.0 / 255.0;
};

// How a render of this scene is compared with its POV-Ray reference (image_compare.h).
struct ComparisonThresholds {
    double absolute = 1e-3;          // per channel, after rounding our value as the reference is stored (half, or 8-bit sRGB)
    double maxShareOver = 0.0005;    // share of pixels allowed above `absolute`
};

struct Scene {
    std::string name;
    std::filesystem::path file;  // the scene file it came from (empty when parsed from a string)
    int width = 128;
    int height = 96;
    CameraSpec camera;
    std::vector<Light> lights;
    std::vector<Object> objects;
    GlobalSettings global;
    ComparisonThresholds thresholds;
};

// Reads and validates a whole scene file; throws SceneError. Relative mesh paths are resolved
// against the scene file's folder.
Scene loadScene(const std::filesystem::path& file);

// Parses scene JSON text; `file` is used in messages and `baseDir` for mesh files.
Scene parseScene(const std::string& text, const std::string& file,
                 const std::filesystem::path& baseDir);

}  // namespace shadecheck::render
