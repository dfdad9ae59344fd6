#include "render/scene.h"

#include <cmath>
#include <functional>
#include <initializer_list>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "io/json_reader.h"
#include "io/printable_text.h"
#include "io/read_file.h"
#include "models/povray_finish.h"
#include "render/coordinate_limit.h"
#include "models/registry.h"

namespace shadecheck::render {
namespace {

using Json = nlohmann::json;
using Node = JsonNode;

std::string formatValue(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
}

// A scene's name names its report case, its image files and its reproduce line: printable text
// (io/printable_text.h).
std::string name(const Node& node) {
    const std::string text = node.string();
    if (text.empty()) node.fail("expected a name, got the empty string");
    if (const auto at = firstControlCharacter(text))
        node.fail("the control character " + at->describe() + " at byte " + std::to_string(at->offset) +
                  "; a name is printable text");
    return text;
}

Vec3d vec3(const Node& node) {
    if (!node.value().is_array() || node.value().size() != 3)
        node.fail("expected an array of three numbers, got " + JsonNode::shortDump(node.value()));
    return {node.at(0).numberIn(-kMaxCoordinate, kMaxCoordinate), node.at(1).numberIn(-kMaxCoordinate, kMaxCoordinate),
            node.at(2).numberIn(-kMaxCoordinate, kMaxCoordinate)};
}

Vec3d nonZeroVec3(const Node& node) {
    Vec3d v = vec3(node);
    if (!(length(v) > 1e-10)) node.fail("vector must not be zero");
    return v;
}

// A colour: one number (grey) or [r, g, b]; every channel finite and ≥ 0.
Rgbd color(const Node& node) {
    if (node.value().is_number()) {
        double v = node.numberIn(0.0, HUGE_VAL);
        return Rgbd(v);
    }
    if (!node.value().is_array() || node.value().size() != 3)
        node.fail("expected a number or [r, g, b], got " + JsonNode::shortDump(node.value()));
    return {node.at(0).numberIn(0.0, HUGE_VAL), node.at(1).numberIn(0.0, HUGE_VAL),
            node.at(2).numberIn(0.0, HUGE_VAL)};
}

template <typename T, typename F>
void optional(const Node& node, const char* key, T& target, F&& read) {
    if (node.has(key)) target = std::invoke(read, node.at(key));
}

CameraSpec parseCamera(const Node& node, double aspect) {
    node.requireObject({"type", "location", "look_at", "right", "up", "direction", "sky", "angle"});
    CameraSpec c;
    if (node.has("type")) {
        std::string type = node.at("type").string();
        if (type == "perspective") c.type = CameraType::Perspective;
        else if (type == "orthographic") c.type = CameraType::Orthographic;
        else node.at("type").fail("unknown camera type '" + type + "' (perspective, orthographic)");
    }
    optional(node, "location", c.location, vec3);
    if (node.has("look_at")) c.lookAt = vec3(node.at("look_at"));
    c.right = node.has("right") ? nonZeroVec3(node.at("right")) : Vec3d{aspect, 0, 0};
    if (node.has("up")) c.up = nonZeroVec3(node.at("up"));
    if (node.has("direction")) c.direction = nonZeroVec3(node.at("direction"));
    if (node.has("sky")) c.sky = nonZeroVec3(node.at("sky"));
    if (node.has("angle")) {
        c.angle = node.at("angle").numberIn(0.0, 180.0, true, true);
        // The angle sets the distance to the image plane, |right|/(2 tan(angle/2)) (POV-Ray's
        // camera); it too must stay within kMaxCoordinate, or the primary rays' directions overflow.
        const double planeDistance = length(c.right) / (2.0 * std::tan(*c.angle * kPi<double> / 360.0));
        if (!(planeDistance <= kMaxCoordinate))
            node.at("angle").fail("value " + formatValue(*c.angle) + " puts the image plane " + formatValue(planeDistance) +
                                  " away (|right| / (2 tan(angle/2))), beyond " + formatValue(kMaxCoordinate));
    }
    if (c.lookAt && !(length(*c.lookAt - c.location) > 1e-10))
        node.at("look_at").fail("look_at equals location");
    return c;
}

Light parseLight(const Node& node) {
    node.requireObject({"type", "position", "color", "point_at", "radius", "falloff", "tightness",
                         "fade_distance", "fade_power", "shadowless"});
    Light l;
    node.requireKey("position");
    std::string type = node.has("type") ? node.at("type").string() : "point";
    if (type == "point") l.type = LightType::Point;
    else if (type == "parallel") l.type = LightType::Parallel;
    else if (type == "spot") l.type = LightType::Spot;
    else node.at("type").fail("unknown light type '" + type + "' (point, parallel, spot)");
    l.position = vec3(node.at("position"));
    optional(node, "color", l.color, color);
    if (l.type == LightType::Point) {
        for (const char* key : {"point_at", "radius", "falloff", "tightness"})
            if (node.has(key)) node.at(key).fail(std::string("'") + key + "' applies only to parallel and spot lights");
    } else {
        node.requireKey("point_at");
        l.pointAt = vec3(node.at("point_at"));
        if (!(length(l.pointAt - l.position) > 1e-10)) node.at("point_at").fail("point_at equals position");
    }
    if (l.type != LightType::Spot) {
        for (const char* key : {"radius", "falloff", "tightness"})
            if (node.has(key)) node.at(key).fail(std::string("'") + key + "' applies only to spot lights");
    }
    if (node.has("radius")) l.radius = node.at("radius").numberIn(0.0, 90.0);
    if (node.has("falloff")) l.falloff = node.at("falloff").numberIn(0.0, 90.0);
    if (node.has("tightness")) l.tightness = node.at("tightness").numberIn(0.0, 1e4);
    if (l.type == LightType::Spot && l.falloff < l.radius)
        node.fail("spot falloff " + formatValue(l.falloff) + " is smaller than radius " + formatValue(l.radius));
    if (node.has("fade_distance")) l.fadeDistance = node.at("fade_distance").numberIn(0.0, HUGE_VAL, true);
    if (node.has("fade_power")) l.fadePower = node.at("fade_power").numberIn(0.0, 1e3);
    optional(node, "shadowless", l.shadowless, &Node::boolean);
    return l;
}

Reflection parseReflection(const Node& node) {
    Reflection r;
    if (node.value().is_number() || node.value().is_array()) {
        r.min = r.max = color(node);
        return r;
    }
    node.requireObject({"color", "min", "max", "fresnel", "falloff", "exponent", "metallic"});
    if (node.has("color") && (node.has("min") || node.has("max")))
        node.at("color").fail("give either 'color' or 'min'/'max', not both");
    optional(node, "fresnel", r.fresnel, &Node::boolean);
    if (node.has("color")) {
        r.max = color(node.at("color"));
        // POV-Ray: reflection{c fresnel} sets min to 0, reflection{c} sets min = max = c (§4.1).
        r.min = r.fresnel ? Rgbd(0.0) : r.max;
    } else {
        node.requireKey("max");
        r.max = color(node.at("max"));
        if (node.has("min")) r.min = color(node.at("min"));
    }
    if (node.has("falloff")) r.falloff = node.at("falloff").numberIn(0.0, 1e3);
    if (node.has("exponent")) r.exponent = node.at("exponent").numberIn(0.0, 1e3, true);
    if (node.has("metallic")) r.metallic = node.at("metallic").numberIn(0.0, 1.0);
    return r;
}

Finish parseFinish(const Node& node) {
    node.requireObject({"ambient", "emission", "diffuse", "diffuse_albedo", "brilliance", "phong",
                         "phong_albedo", "phong_size", "specular", "specular_albedo", "roughness",
                         "metallic", "reflection"});
    for (const char* key : {"diffuse", "phong", "specular"}) {
        std::string albedo = std::string(key) + "_albedo";
        if (node.has(key) && node.has(albedo))
            node.at(albedo).fail("give either '" + std::string(key) + "' or '" + albedo + "', not both");
    }
    Finish f;
    optional(node, "ambient", f.ambient, color);
    optional(node, "emission", f.emission, color);
    if (node.has("brilliance")) f.brilliance = node.at("brilliance").numberIn(0.0, 1e3);
    if (node.has("phong_size")) f.phongSize = node.at("phong_size").numberIn(0.0, 1e6);
    if (node.has("roughness")) f.roughness = node.at("roughness").numberIn(0.0, 1.0, true);
    if (node.has("diffuse")) f.diffuse = node.at("diffuse").numberIn(0.0, 1e3);
    if (node.has("phong")) f.phong = node.at("phong").numberIn(0.0, 1e3);
    if (node.has("specular")) f.specular = node.at("specular").numberIn(0.0, 1e3);
    // POV-Ray 3.7's albedo forms (§2.5), applied with this block's brilliance, phong_size and
    // roughness.
    if (node.has("diffuse_albedo"))
        f.diffuse = povrayDiffuseFromAlbedo(node.at("diffuse_albedo").numberIn(0.0, 1e3), f.brilliance);
    if (node.has("phong_albedo")) f.phong = povrayPhongFromAlbedo(node.at("phong_albedo").numberIn(0.0, 1e3), f.phongSize);
    if (node.has("specular_albedo"))
        f.specular = povraySpecularFromAlbedo(node.at("specular_albedo").numberIn(0.0, 1e3),
                                              povraySpecularExponent(f.roughness));
    if (node.has("metallic")) f.metallic = node.at("metallic").numberIn(0.0, 1.0);
    optional(node, "reflection", f.reflection, parseReflection);
    return f;
}

MaterialSpec parseMaterial(const Node& node) {
    node.requireObject({"model", "parameters"});
    node.requireKey("model");
    MaterialSpec m;
    m.model = node.at("model").string();
    const ModelEntry* entry = findModel(m.model);
    if (!entry) {
        std::string names;
        for (const auto& e : builtinModels()) names += (names.empty() ? "" : ", ") + e.info.name;
        node.at("model").fail("unknown model '" + m.model + "' (known: " + names + ")");
    }
    m.parameters = ParameterSet::defaults(entry->schema);
    if (node.has("parameters")) {
        Node params = node.at("parameters");
        if (!params.value().is_object()) params.fail("expected an object of parameter values");
        for (const auto& item : params.value().items()) {
            const Node p = params.at(item.key());
            const ParameterSpec* spec = nullptr;
            for (const auto& s : entry->schema) spec = s.name == item.key() ? &s : spec;
            if (!spec) {
                std::string names;
                for (const auto& s : entry->schema) names += (names.empty() ? "" : ", ") + s.name;
                p.fail("unknown parameter '" + item.key() + "' of model '" + m.model + "' (" + names + ")");
            }
            double lo = spec->min, hi = spec->max;
            if (spec->kind == ParameterKind::Scalar) {
                m.parameters.set(spec->name, p.numberIn(lo, hi));
            } else if (p.value().is_number()) {
                m.parameters.set(spec->name, Rgbd(p.numberIn(lo, hi)));
            } else {
                if (!p.value().is_array() || p.value().size() != 3)
                    p.fail("expected a number or [r, g, b], got " + JsonNode::shortDump(p.value()));
                m.parameters.set(spec->name, Rgbd(p.at(0).numberIn(lo, hi), p.at(1).numberIn(lo, hi),
                                                  p.at(2).numberIn(lo, hi)));
            }
        }
    }
    try {
        validateParameters(entry->schema, m.parameters);
    } catch (const ParameterError& e) {
        node.fail(e.what());
    }
    return m;
}

std::shared_ptr<const Mesh> parseMesh(const Node& node, const std::filesystem::path& baseDir) {
    bool smooth = node.has("smooth") && node.at("smooth").boolean();
    int sources = int(node.has("file")) + int(node.has("generator")) + int(node.has("vertices"));
    if (sources != 1) node.fail("a mesh needs exactly one of 'file', 'generator' or 'vertices'");
    Mesh mesh;
    if (node.has("file")) {
        Node fileNode = node.at("file");
        std::filesystem::path path = baseDir / fileNode.string();
        if (!std::filesystem::exists(path)) fileNode.fail("mesh file '" + path.string() + "' does not exist");
        std::string ext = path.extension().string();
        try {
            if (ext == ".obj") mesh = readObj(path, smooth);
            else if (ext == ".ply") mesh = readPly(path, smooth);
            else fileNode.fail("unknown mesh file type '" + ext + "' (.obj, .ply)");
        } catch (const JsonInputError&) {
            throw;
        } catch (const MeshError& e) {
            fileNode.fail(e.what());
        } catch (const std::exception& e) {
            fileNode.fail(e.what());
        }
    } else if (node.has("generator")) {
        Node g = node.at("generator");
        g.requireObject({"type", "center", "radius", "subdivisions"});
        g.requireKey("type");
        if (g.at("type").string() != "cube_sphere")
            g.at("type").fail("unknown generator '" + g.at("type").string() + "' (cube_sphere)");
        CubeSphereGenerator cs;
        optional(g, "center", cs.center, vec3);
        if (g.has("radius")) cs.radius = g.at("radius").numberIn(0.0, 1e6, true);
        if (g.has("subdivisions")) cs.subdivisions = static_cast<int>(g.at("subdivisions").integerIn(1, 1000));
        mesh = generateCubeSphere(cs, smooth);
    } else {
        Node vertices = node.at("vertices");
        if (!vertices.value().is_array() || vertices.value().empty()) vertices.fail("expected an array of [x, y, z]");
        for (std::size_t k = 0; k < vertices.value().size(); ++k)
            mesh.vertices.push_back(vecCast<float>(vec3(vertices.at(k))));
        node.requireKey("triangles");
        Node triangles = node.at("triangles");
        if (!triangles.value().is_array() || triangles.value().empty()) triangles.fail("expected an array of [i, j, k]");
        const int last = static_cast<int>(mesh.vertices.size()) - 1;
        for (std::size_t k = 0; k < triangles.value().size(); ++k) {
            Node t = triangles.at(k);
            if (!t.value().is_array() || t.value().size() != 3) t.fail("expected three vertex indices");
            mesh.triangles.push_back({static_cast<std::uint32_t>(t.at(0).integerIn(0, last)),
                                      static_cast<std::uint32_t>(t.at(1).integerIn(0, last)),
                                      static_cast<std::uint32_t>(t.at(2).integerIn(0, last))});
        }
        mesh.smooth = smooth;
        if (node.has("normals")) {
            Node normals = node.at("normals");
            if (!normals.value().is_array() || normals.value().size() != mesh.vertices.size())
                normals.fail("expected one normal per vertex (" + std::to_string(mesh.vertices.size()) + ")");
            for (std::size_t k = 0; k < normals.value().size(); ++k)
                mesh.normals.push_back(vecCast<float>(normalize(nonZeroVec3(normals.at(k)))));
        } else if (smooth) {
            node.fail("a smooth inline mesh needs 'normals'");
        }
        if (!smooth) mesh.normals.clear();
    }
    return std::make_shared<const Mesh>(std::move(mesh));
}

Object parseObject(const Node& node, const std::filesystem::path& baseDir) {
    node.requireKey("type");
    std::string type = node.at("type").string();
    const std::initializer_list<const char*> common = {"type", "pigment", "finish", "interior",
                                                       "material", "no_shadow"};
    auto keys = [&](std::initializer_list<const char*> own) {
        std::vector<const char*> all(common);
        all.insert(all.end(), own.begin(), own.end());
        return all;
    };
    std::vector<const char*> allowed;
    Object o;
    if (type == "sphere") {
        o.shape = ShapeType::Sphere;
        allowed = keys({"center", "radius"});
    } else if (type == "plane") {
        o.shape = ShapeType::Plane;
        allowed = keys({"normal", "distance"});
    } else if (type == "box") {
        o.shape = ShapeType::Box;
        allowed = keys({"corner1", "corner2"});
    } else if (type == "mesh") {
        o.shape = ShapeType::Mesh;
        allowed = keys({"file", "generator", "vertices", "triangles", "normals", "smooth"});
    } else {
        node.at("type").fail("unknown object type '" + type + "' (sphere, plane, box, mesh)");
    }
    if (!node.value().is_object()) node.fail("expected an object");
    for (const auto& item : node.value().items()) {
        bool known = false;
        for (const char* key : allowed) known = known || item.key() == key;
        if (!known) node.at(item.key()).fail("unknown key '" + item.key() + "' for a " + type);
    }
    switch (o.shape) {
        case ShapeType::Sphere:
            node.requireKey("radius");
            optional(node, "center", o.center, vec3);
            o.radius = node.at("radius").numberIn(0.0, 1e6, true);
            break;
        case ShapeType::Plane:
            node.requireKey("normal");
            o.normal = normalize(nonZeroVec3(node.at("normal")));
            if (node.has("distance")) o.distance = node.at("distance").numberIn(-kMaxCoordinate, kMaxCoordinate);
            break;
        case ShapeType::Box:
            node.requireKey("corner1");
            node.requireKey("corner2");
            o.corner1 = vec3(node.at("corner1"));
            o.corner2 = vec3(node.at("corner2"));
            break;
        case ShapeType::Mesh:
            o.mesh = parseMesh(node, baseDir);
            break;
    }
    optional(node, "pigment", o.pigment, color);
    if (node.has("finish")) o.finish = parseFinish(node.at("finish"));
    if (node.has("interior")) {
        Node interior = node.at("interior");
        interior.requireObject({"ior"});
        if (interior.has("ior")) o.finish.ior = interior.at("ior").numberIn(0.0, 100.0, true);
    }
    if (node.has("material")) o.material = parseMaterial(node.at("material"));
    optional(node, "no_shadow", o.noShadow, &Node::boolean);
    return o;
}

GlobalSettings parseGlobal(const Node& node) {
    node.requireObject({"ambient_light", "background", "max_trace_level", "adc_bailout"});
    GlobalSettings g;
    optional(node, "ambient_light", g.ambientLight, color);
    optional(node, "background", g.background, color);
    if (node.has("max_trace_level")) g.maxTraceLevel = static_cast<int>(node.at("max_trace_level").integerIn(1, 256));
    if (node.has("adc_bailout")) g.adcBailout = node.at("adc_bailout").numberIn(0.0, 1.0);
    return g;
}

Scene parseRoot(const Node& root, const std::filesystem::path& baseDir) {
    root.requireObject({"name", "description", "image", "camera", "global_settings", "lights",
                         "objects", "comparison"});
    Scene s;
    if (root.has("name")) s.name = name(root.at("name"));
    if (root.has("description")) root.at("description").string();
    root.requireKey("image");
    Node image = root.at("image");
    image.requireObject({"width", "height"});
    image.requireKey("width");
    image.requireKey("height");
    s.width = static_cast<int>(image.at("width").integerIn(1, kMaxImageSide));
    s.height = static_cast<int>(image.at("height").integerIn(1, kMaxImageSide));
    root.requireKey("camera");
    s.camera = parseCamera(root.at("camera"), double(s.width) / double(s.height));
    if (root.has("global_settings")) s.global = parseGlobal(root.at("global_settings"));
    for (const char* key : {"lights", "objects"}) {
        if (root.has(key) && !root.at(key).value().is_array()) root.at(key).fail("expected an array");
    }
    if (root.has("lights")) {
        Node lights = root.at("lights");
        for (std::size_t k = 0; k < lights.value().size(); ++k) s.lights.push_back(parseLight(lights.at(k)));
    }
    root.requireKey("objects");
    Node objects = root.at("objects");
    for (std::size_t k = 0; k < objects.value().size(); ++k)
        s.objects.push_back(parseObject(objects.at(k), baseDir));
    if (root.has("comparison")) {
        Node c = root.at("comparison");
        c.requireObject({"absolute", "max_share_over"});
        if (c.has("absolute")) s.thresholds.absolute = c.at("absolute").numberIn(0.0, 1e3);
        if (c.has("max_share_over")) s.thresholds.maxShareOver = c.at("max_share_over").numberIn(0.0, 1.0);
    }
    return s;
}

}  // namespace

Scene parseScene(const std::string& text, const std::string& file, const std::filesystem::path& baseDir) {
    try {
        const Json document = parseJsonDocument(text, file);
        return parseRoot(Node(document, file), baseDir);
    } catch (const JsonInputError& e) {
        throw SceneError(e.what());
    }
}

Scene loadScene(const std::filesystem::path& file) {
    std::string text;
    try {
        text = readFileWhole(file, kMaxSceneFileBytes);
    } catch (const InputFileError& e) {
        throw SceneError(file.string() + ": cannot read the scene file: " + e.problem());
    }
    Scene scene = parseScene(text, file.string(), file.parent_path());
    scene.file = file;
    if (scene.name.empty()) scene.name = file.parent_path().filename().string();
    return scene;
}

}  // namespace shadecheck::render
