// Triangle meshes for scenes: storage (float, as POV-Ray stores mesh data), the OBJ and PLY
// readers, and the documented procedural generator (a cube sphere) that keeps big meshes out of
// the repository.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/exit_status.h"
#include "models/vec.h"

namespace shadecheck::render {

// A malformed or unreadable mesh file. The message is "file:line: problem" and says what was
// expected there.
class MeshError : public std::runtime_error, public BadInput {
public:
    using std::runtime_error::runtime_error;
};

// The largest mesh a file may describe: 2^24 vertices and 2^24 triangles (192 MiB of vertex data
// and 192 MiB of indices before Embree's BVH). A header or generator claiming more is refused
// before anything is allocated, with these limits in the message.
inline constexpr std::uint64_t kMaxMeshVertices = 1ull << 24;
inline constexpr std::uint64_t kMaxMeshTriangles = 1ull << 24;

// A sphere built from a cube whose six faces are split into n×n quads (two triangles each) and
// whose vertices are pushed onto the sphere: for face grid point p on the cube [-1,1]^3,
// q = p/|p|, vertex = center + radius·q and vertex normal = q. 12·n² triangles.
struct CubeSphereGenerator {
    Vec3<double> center{0, 0, 0};
    double radius = 1.0;
    int subdivisions = 8;
};

struct Mesh {
    std::vector<Vec3<float>> vertices;
    std::vector<Vec3<float>> normals;  // per vertex; empty for a flat mesh
    std::vector<std::array<std::uint32_t, 3>> triangles;
    bool smooth = false;  // interpolate the vertex normals (they must exist)
    std::optional<CubeSphereGenerator> generator;  // set when built by the generator

    std::size_t triangleCount() const { return triangles.size(); }
};

// Cube-sphere face f ∈ [0,6), grid point (i, j) ∈ [0,n]²: the point on the cube surface before
// projection. Shared by the generator and the POV-Ray exporter's SDL loop so both build the same
// vertices.
Vec3<double> cubeSpherePoint(int face, int i, int j, int n);

Mesh generateCubeSphere(const CubeSphereGenerator& g, bool smooth);

// Wavefront OBJ: `v`, `vn`, `f` (polygons are fanned into triangles; `v/t/n` forms accepted;
// other statements are ignored). Throws MeshError naming the file and line.
Mesh readObj(const std::filesystem::path& file, bool smooth);

// ASCII PLY 1.0 with float/double vertex x y z [nx ny nz] and face vertex lists. Throws MeshError
// naming the file and line.
Mesh readPly(const std::filesystem::path& file, bool smooth);

// The same readers on text already in memory (`file` is used in messages only): for the fuzzers.
Mesh parseObj(const std::string& text, const std::filesystem::path& file, bool smooth);
Mesh parsePly(const std::string& text, const std::filesystem::path& file, bool smooth);

}  // namespace shadecheck::render
