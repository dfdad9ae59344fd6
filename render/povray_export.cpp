#include "render/povray_export.h"

#include <charconv>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"
#include "io/command_line.h"

namespace shadecheck::render {
namespace {

// Shortest digits that read back to the same double.
std::string num(double v) {
    char buffer[64];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    if (ec != std::errc()) throw std::runtime_error("cannot format number");
    return std::string(buffer, end);
}

// Appended piece by piece: GCC 12 reports a false -Wrestrict on `"<" + std::string`.
std::string triple(const char* prefix, double a, double b, double c) {
    std::string s(prefix);
    s.append(num(a)).append(", ").append(num(b)).append(", ").append(num(c)).append(">");
    return s;
}
std::string vec(const Vec3d& v) { return triple("<", v.x, v.y, v.z); }
std::string rgb(const Rgbd& c) { return triple("rgb <", c.r, c.g, c.b); }
std::string vecf(const Vec3<float>& v) { return vec(vecCast<double>(v)); }

void writeCamera(std::ostream& out, const CameraSpec& c) {
    out << "camera {\n  " << (c.type == CameraType::Orthographic ? "orthographic" : "perspective") << "\n";
    out << "  location " << vec(c.location) << "\n";
    out << "  right " << vec(c.right) << "\n";
    out << "  up " << vec(c.up) << "\n";
    if (c.direction) out << "  direction " << vec(*c.direction) << "\n";
    if (c.sky) out << "  sky " << vec(*c.sky) << "\n";
    if (c.angle) out << "  angle " << num(*c.angle) << "\n";
    if (c.lookAt) out << "  look_at " << vec(*c.lookAt) << "\n";
    out << "}\n\n";
}

void writeLight(std::ostream& out, const Light& l) {
    out << "light_source {\n  " << vec(l.position) << "\n  color " << rgb(l.color) << "\n";
    if (l.type == LightType::Parallel) out << "  parallel\n  point_at " << vec(l.pointAt) << "\n";
    if (l.type == LightType::Spot)
        out << "  spotlight\n  point_at " << vec(l.pointAt) << "\n  radius " << num(l.radius) << "\n  falloff "
            << num(l.falloff) << "\n  tightness " << num(l.tightness) << "\n";
    if (l.fadeDistance > 0.0) out << "  fade_distance " << num(l.fadeDistance) << "\n";
    if (l.fadePower > 0.0) out << "  fade_power " << num(l.fadePower) << "\n";
    if (l.shadowless) out << "  shadowless\n";
    out << "}\n\n";
}

void writeTexture(std::ostream& out, const Object& o) {
    const Finish& f = o.finish;
    out << "  texture {\n    pigment { " << rgb(o.pigment) << " }\n    finish {\n";
    out << "      ambient " << rgb(f.ambient) << "\n      emission " << rgb(f.emission) << "\n";
    out << "      diffuse " << num(f.diffuse) << "\n      brilliance " << num(f.brilliance) << "\n";
    out << "      phong " << num(f.phong) << "\n      phong_size " << num(f.phongSize) << "\n";
    out << "      specular " << num(f.specular) << "\n      roughness " << num(f.roughness) << "\n";
    if (f.metallic > 0.0) out << "      metallic " << num(f.metallic) << "\n";
    const Reflection& r = f.reflection;
    if (r.enabled()) {
        out << "      reflection {\n        " << rgb(r.min) << ", " << rgb(r.max) << "\n";
        if (r.fresnel) out << "        fresnel on\n";
        out << "        falloff " << num(r.falloff) << "\n        exponent " << num(r.exponent) << "\n";
        if (r.metallic > 0.0) out << "        metallic " << num(r.metallic) << "\n";
        out << "      }\n";
    }
    out << "    }\n  }\n";
    if (f.ior != 1.0) out << "  interior { ior " << num(f.ior) << " }\n";
    if (o.noShadow) out << "  no_shadow\n";
}

// The cube-sphere generator as SDL loops that compute the same doubles as generateCubeSphere
// (same operations in the same order), so the committed .pov stays small.
void writeCubeSphere(std::ostream& out, const Mesh& mesh) {
    const CubeSphereGenerator& g = *mesh.generator;
    out << "  // cube_sphere generator: " << mesh.triangleCount() << " triangles\n";
    out << "  #local N = " << g.subdivisions << ";\n";
    out << "  #local Centre = " << vec(g.center) << ";\n";
    out << "  #local Radius = " << num(g.radius) << ";\n";
    const char* point =
        "      #local U = -1 + 2 * I / N;\n"
        "      #local V = -1 + 2 * J / N;\n"
        "      #local S = 1 - 2 * mod(F, 2);\n"
        "      #switch (div(F, 2))\n"
        "        #case (0) #local P = <S, U, V>; #break\n"
        "        #case (1) #local P = <V, S, U>; #break\n"
        "        #else #local P = <U, V, S>;\n"
        "      #end\n"
        "      #local Q = P / vlength(P);\n";
    out << "  vertex_vectors { 6 * (N + 1) * (N + 1)\n";
    out << "    #for (F, 0, 5) #for (J, 0, N) #for (I, 0, N)\n" << point
        << "      , Centre + Radius * Q\n    #end #end #end\n  }\n";
    if (mesh.smooth) {
        out << "  normal_vectors { 6 * (N + 1) * (N + 1)\n";
        out << "    #for (F, 0, 5) #for (J, 0, N) #for (I, 0, N)\n" << point << "      , Q\n    #end #end #end\n  }\n";
    }
    const char* faces =
        "    #for (F, 0, 5) #for (J, 0, N - 1) #for (I, 0, N - 1)\n"
        "      #local A = F * (N + 1) * (N + 1) + J * (N + 1) + I;\n"
        "      , <A, A + 1, A + N + 2>, <A, A + N + 2, A + N + 1>\n"
        "    #end #end #end\n";
    out << "  face_indices { 12 * N * N\n" << faces << "  }\n";
    if (mesh.smooth) out << "  normal_indices { 12 * N * N\n" << faces << "  }\n";
}

void writeMesh(std::ostream& out, const Mesh& mesh) {
    out << "mesh2 {\n";
    if (mesh.generator) {
        writeCubeSphere(out, mesh);
        return;
    }
    out << "  vertex_vectors { " << mesh.vertices.size() << "\n";
    for (const auto& v : mesh.vertices) out << "    , " << vecf(v) << "\n";
    out << "  }\n";
    if (mesh.smooth) {
        out << "  normal_vectors { " << mesh.normals.size() << "\n";
        for (const auto& n : mesh.normals) out << "    , " << vecf(n) << "\n";
        out << "  }\n";
    }
    auto indices = [&](const char* block) {
        out << "  " << block << " { " << mesh.triangles.size() << "\n";
        for (const auto& t : mesh.triangles) out << "    , <" << t[0] << ", " << t[1] << ", " << t[2] << ">\n";
        out << "  }\n";
    };
    indices("face_indices");
    if (mesh.smooth) indices("normal_indices");
}

}  // namespace

std::string toPovray(const Scene& scene) {
    std::ostringstream out;
    const GlobalSettings& g = scene.global;
    out << "#version 3.7;\n";
    out << "// Generated by shadecheck from scene.json (" << scene.name << "): do not edit.\n\n";
    out << "global_settings {\n  assumed_gamma 1.0\n  ambient_light " << rgb(g.ambientLight)
        << "\n  max_trace_level " << g.maxTraceLevel << "\n  adc_bailout " << num(g.adcBailout) << "\n}\n\n";
    out << "background { " << rgb(g.background) << " }\n\n";
    writeCamera(out, scene.camera);
    for (const Light& l : scene.lights) writeLight(out, l);
    for (const Object& o : scene.objects) {
        switch (o.shape) {
            case ShapeType::Sphere:
                out << "sphere {\n  " << vec(o.center) << ", " << num(o.radius) << "\n";
                break;
            case ShapeType::Plane:
                out << "plane {\n  " << vec(o.normal) << ", " << num(o.distance) << "\n";
                break;
            case ShapeType::Box:
                out << "box {\n  " << vec(o.corner1) << ", " << vec(o.corner2) << "\n";
                break;
            case ShapeType::Mesh:
                writeMesh(out, *o.mesh);
                break;
        }
        writeTexture(out, o);
        out << "}\n\n";
    }
    return out.str();
}

void writePovray(const Scene& scene, const std::filesystem::path& file) { writeFileAtomically(file, toPovray(scene)); }

std::vector<std::string> povrayArguments(const Scene& scene, const std::filesystem::path& pov,
                                         const std::filesystem::path& exr) {
    return {"povray", "+I" + pov.string(), "+O" + exr.string(), "+FE", "+W" + std::to_string(scene.width),
            "+H" + std::to_string(scene.height), "-A", "-D", "-V", "-GA", "+Q9"};
}

std::string povrayCommand(const Scene& scene, const std::filesystem::path& pov, const std::filesystem::path& exr) {
    return shellCommand(povrayArguments(scene, pov, exr));
}

}  // namespace shadecheck::render
