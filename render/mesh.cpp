#include "render/mesh.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>

#include "io/line_words.h"
#include "io/read_file.h"
#include "render/coordinate_limit.h"

namespace shadecheck::render {
namespace {

[[noreturn]] void fail(const std::filesystem::path& file, long long line, const std::string& problem) {
    throw MeshError(file.string() + ":" + std::to_string(line) + ": " + problem);
}

template <typename Integer>
std::optional<Integer> parseInteger(std::string_view token) {
    Integer value{};
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
    return value;
}

// How large a number may be: a position lies in the scene's coordinate range, any other value
// (a normal, which is normalised; a property nothing reads) fits a float, as mesh data is stored.
enum class Range { Position, Float };

const char* rangeText(Range range) {
    return range == Range::Position ? "within ±1e7, the scene's coordinate range" : "within float range";
}

std::optional<double> parseNumber(std::string_view token, Range range) {
    double value = 0.0;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
    const double bound = range == Range::Position ? kMaxCoordinate : 3.0e38;  // FLT_MAX ≈ 3.4e38
    if (!std::isfinite(value) || std::abs(value) > bound) return std::nullopt;
    return value;
}

Vec3<float> threeNumbers(const std::vector<std::string_view>& w, std::size_t first, const std::filesystem::path& file,
                         long long line, const char* what, Range range) {
    if (w.size() < first + 3) fail(file, line, std::string("expected three numbers for ") + what);
    double v[3];
    for (int k = 0; k < 3; ++k) {
        auto parsed = parseNumber(w[first + k], range);
        if (!parsed)
            fail(file, line, std::string("expected a finite number (") + rangeText(range) + ") for " + what + ", got " +
                                 quotedToken(w[first + k]));
        v[k] = *parsed;
    }
    return vecCast<float>(Vec3<double>{v[0], v[1], v[2]});
}

// The longest line a mesh file may have: the longest statement either format needs (a face of
// a few hundred corners) is a few KiB, and a file that is one endless line is refused after
// this many bytes instead of being read into memory.
constexpr std::size_t kMaxMeshLineBytes = 1 << 16;

// Reads the next line into `line` (without its '\n'); false at the end of the input.
bool readLine(std::istream& in, std::string& line, const std::filesystem::path& file, long long lineNumber) {
    line.clear();
    std::streambuf& buffer = *in.rdbuf();
    for (int c = buffer.sbumpc(); c != std::char_traits<char>::eof(); c = buffer.sbumpc()) {
        if (c == '\n') return true;
        if (line.size() == kMaxMeshLineBytes)
            fail(file, lineNumber, "line longer than " + std::to_string(kMaxMeshLineBytes) + " bytes");
        line.push_back(static_cast<char>(c));
    }
    return !line.empty();
}

void requireNonZero(const Vec3<float>& n, const std::filesystem::path& file, long long line) {
    if (!(length(vecCast<double>(n)) > 0.0)) fail(file, line, "a vertex normal must not be zero");
}

void checkTriangleLimit(const Mesh& mesh, std::size_t adding, const std::filesystem::path& file, long long line) {
    if (mesh.triangles.size() + adding > kMaxMeshTriangles)
        fail(file, line, "more than " + std::to_string(kMaxMeshTriangles) + " triangles (the limit of a mesh)");
}

// Vertex normals for a smooth mesh read without them: the area-weighted face normals.
void addAreaWeightedNormals(Mesh& mesh) {
    std::vector<Vec3<double>> sum(mesh.vertices.size());
    for (const auto& t : mesh.triangles) {
        Vec3<double> a = vecCast<double>(mesh.vertices[t[0]]);
        Vec3<double> n = cross(vecCast<double>(mesh.vertices[t[1]]) - a,
                               vecCast<double>(mesh.vertices[t[2]]) - a);
        for (std::uint32_t v : t) sum[v] += n;
    }
    mesh.normals.clear();
    // A vertex touched only by degenerate triangles has no direction of its own: +z keeps the
    // normal finite (such a vertex spans no area, so it shades nothing).
    for (const auto& n : sum)
        mesh.normals.push_back(length(n) > 0.0 ? vecCast<float>(normalize(n)) : Vec3<float>{0, 0, 1});
}

Mesh readObjStream(std::istream& in, const std::filesystem::path& file, bool smooth) {
    Mesh mesh;
    mesh.smooth = smooth;
    std::vector<Vec3<float>> fileNormals;
    std::vector<std::uint32_t> normalOfVertex;
    std::string line;
    long long lineNumber = 0;
    // OBJ indices are 1-based; negative ones count back from the last element defined so far.
    auto toIndex = [&](std::string_view token, std::size_t count, const char* what) -> std::uint32_t {
        auto index = parseInteger<long long>(token);
        if (!index) fail(file, lineNumber, std::string("expected an integer ") + what + " index, got " + quotedToken(token));
        long long resolved = *index > 0 ? *index - 1 : static_cast<long long>(count) + *index;
        if (*index == 0 || resolved < 0 || resolved >= static_cast<long long>(count))
            fail(file, lineNumber, std::string(what) + " index " + std::to_string(*index) + " out of range (" +
                                       std::to_string(count) + " defined so far)");
        return static_cast<std::uint32_t>(resolved);
    };
    while (readLine(in, line, file, lineNumber + 1)) {
        ++lineNumber;
        const std::vector<std::string_view> w = lineWords(line);
        if (w.empty() || w[0][0] == '#') continue;
        if (w[0] == "v") {
            if (mesh.vertices.size() >= kMaxMeshVertices)
                fail(file, lineNumber, "more than " + std::to_string(kMaxMeshVertices) + " vertices (the limit of a mesh)");
            mesh.vertices.push_back(threeNumbers(w, 1, file, lineNumber, "a vertex", Range::Position));
            normalOfVertex.push_back(UINT32_MAX);
        } else if (w[0] == "vn") {
            if (fileNormals.size() >= kMaxMeshVertices)
                fail(file, lineNumber, "more than " + std::to_string(kMaxMeshVertices) + " normals (the limit of a mesh)");
            fileNormals.push_back(threeNumbers(w, 1, file, lineNumber, "a normal", Range::Float));
            requireNonZero(fileNormals.back(), file, lineNumber);
        } else if (w[0] == "f") {
            if (w.size() < 4) fail(file, lineNumber, "a face needs at least 3 vertices, got " + std::to_string(w.size() - 1));
            checkTriangleLimit(mesh, w.size() - 3, file, lineNumber);
            std::vector<std::uint32_t> polygon;
            for (std::size_t k = 1; k < w.size(); ++k) {
                // v, v/t, v/t/n or v//n
                std::string_view corner = w[k];
                std::size_t first = corner.find('/');
                std::uint32_t v = toIndex(corner.substr(0, first), mesh.vertices.size(), "vertex");
                if (first != std::string_view::npos) {
                    std::size_t second = corner.find('/', first + 1);
                    if (second != std::string_view::npos) {
                        std::string_view normal = corner.substr(second + 1);
                        if (!normal.empty()) normalOfVertex[v] = toIndex(normal, fileNormals.size(), "normal");
                    }
                }
                polygon.push_back(v);
            }
            for (std::size_t k = 1; k + 1 < polygon.size(); ++k)
                mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
        }
    }
    if (in.bad()) fail(file, lineNumber, "read error");
    if (mesh.triangles.empty()) fail(file, lineNumber, "no faces (expected at least one 'f' line)");
    if (smooth) {
        bool all = !fileNormals.empty();
        for (std::uint32_t n : normalOfVertex) all = all && n != UINT32_MAX;
        if (all) {
            for (std::uint32_t n : normalOfVertex) mesh.normals.push_back(fileNormals[n]);
        } else {
            addAreaWeightedNormals(mesh);
        }
    }
    return mesh;
}

// One element of a PLY header: its name, count and properties (a list property is marked).
struct PlyElement {
    std::string name;
    std::uint64_t count = 0;
    std::vector<std::string> properties;
    std::vector<bool> isList;
    long long headerLine = 0;
};

Mesh readPlyStream(std::istream& in, const std::filesystem::path& file, bool smooth) {
    std::string line;
    long long lineNumber = 1;
    if (!readLine(in, line, file, 1) || lineWords(line) != std::vector<std::string_view>{"ply"})
        fail(file, 1, "not a PLY file (expected 'ply' on the first line)");
    bool haveFormat = false, haveEnd = false;
    std::vector<PlyElement> elements;
    while (readLine(in, line, file, lineNumber + 1)) {
        ++lineNumber;
        const std::vector<std::string_view> w = lineWords(line);
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "format") {
            if (w.size() != 3 || w[1] != "ascii")
                fail(file, lineNumber, "only ASCII PLY is supported (expected 'format ascii 1.0', got " +
                                           quotedToken(line) + ")");
            haveFormat = true;
        } else if (w[0] == "element") {
            if (!haveFormat) fail(file, lineNumber, "'element' before the 'format' line");
            if (w.size() != 3) fail(file, lineNumber, "expected 'element <name> <count>'");
            auto count = parseInteger<std::uint64_t>(w[2]);
            if (!count) fail(file, lineNumber, "element count " + quotedToken(w[2]) + " is not a non-negative integer");
            const std::uint64_t limit = w[1] == "face" ? kMaxMeshTriangles : kMaxMeshVertices;
            if (*count > limit)
                fail(file, lineNumber, "element '" + std::string(w[1]) + "' claims " + std::to_string(*count) +
                                           " items, more than the limit of " + std::to_string(limit));
            for (const auto& e : elements)
                if (e.name == w[1]) fail(file, lineNumber, "element '" + e.name + "' declared twice");
            elements.push_back({std::string(w[1]), *count, {}, {}, lineNumber});
        } else if (w[0] == "property") {
            if (elements.empty()) fail(file, lineNumber, "'property' before any 'element'");
            const bool list = w.size() >= 2 && w[1] == "list";
            if (w.size() != (list ? 5u : 3u))
                fail(file, lineNumber, list ? "expected 'property list <count type> <index type> <name>'"
                                            : "expected 'property <type> <name>'");
            elements.back().properties.emplace_back(w.back());
            elements.back().isList.push_back(list);
        } else if (w[0] == "end_header") {
            haveEnd = true;
            break;
        } else {
            fail(file, lineNumber, "unknown header line " + quotedToken(line));
        }
    }
    if (!haveEnd) fail(file, lineNumber, "the file ends before 'end_header'");

    const PlyElement* vertexElement = nullptr;
    for (const auto& e : elements) vertexElement = e.name == "vertex" ? &e : vertexElement;
    if (!vertexElement) fail(file, lineNumber, "no 'element vertex' in the header");
    auto column = [&](const std::string& name) -> int {
        for (std::size_t k = 0; k < vertexElement->properties.size(); ++k)
            if (vertexElement->properties[k] == name) return static_cast<int>(k);
        return -1;
    };
    const int cx = column("x"), cy = column("y"), cz = column("z");
    const int cnx = column("nx"), cny = column("ny"), cnz = column("nz");
    if (cx < 0 || cy < 0 || cz < 0)
        fail(file, vertexElement->headerLine, "element 'vertex' lacks property x, y or z");
    for (bool list : vertexElement->isList)
        if (list) fail(file, vertexElement->headerLine, "a list property on element 'vertex' is not supported");

    Mesh mesh;
    mesh.smooth = smooth;
    bool vertexDone = false, haveFaces = false;
    for (const auto& e : elements) {
        const bool isFace = e.name == "face";
        if (isFace) {
            if (e.properties.empty() || !e.isList[0] ||
                (e.properties[0] != "vertex_indices" && e.properties[0] != "vertex_index"))
                fail(file, e.headerLine, "element 'face' must start with 'property list ... vertex_indices'");
            if (!vertexDone) fail(file, e.headerLine, "element 'face' must come after element 'vertex'");
            haveFaces = true;
        }
        for (std::uint64_t k = 0; k < e.count; ++k) {
            ++lineNumber;
            if (!readLine(in, line, file, lineNumber))
                fail(file, lineNumber, "the file ends inside element '" + e.name + "' (item " + std::to_string(k) +
                                           " of " + std::to_string(e.count) + ")");
            if (e.name == "vertex") {
                const std::vector<std::string_view> w = lineWords(line);
                if (w.size() < e.properties.size())
                    fail(file, lineNumber, "expected " + std::to_string(e.properties.size()) + " vertex values, got " +
                                               std::to_string(w.size()));
                std::vector<double> values(e.properties.size());
                for (std::size_t c = 0; c < values.size(); ++c) {
                    const int property = static_cast<int>(c);
                    const Range range = property == cx || property == cy || property == cz ? Range::Position : Range::Float;
                    auto parsed = parseNumber(w[c], range);
                    if (!parsed)
                        fail(file, lineNumber, std::string("expected a finite number (") + rangeText(range) +
                                                   ") for vertex property '" + e.properties[c] + "', got " + quotedToken(w[c]));
                    values[c] = *parsed;
                }
                mesh.vertices.push_back(vecCast<float>(Vec3<double>{values[cx], values[cy], values[cz]}));
                if (smooth && cnx >= 0 && cny >= 0 && cnz >= 0) {
                    mesh.normals.push_back(vecCast<float>(Vec3<double>{values[cnx], values[cny], values[cnz]}));
                    requireNonZero(mesh.normals.back(), file, lineNumber);
                }
            } else if (isFace) {
                const std::vector<std::string_view> w = lineWords(line);
                auto count = w.empty() ? std::nullopt : parseInteger<std::uint64_t>(w[0]);
                if (!count) fail(file, lineNumber, "expected the face's vertex count, got " + (w.empty() ? "an empty line" : quotedToken(w[0])));
                if (*count < 3) fail(file, lineNumber, "a face needs at least 3 vertices, got " + std::to_string(*count));
                if (w.size() - 1 < *count)
                    fail(file, lineNumber, "the face lists " + std::to_string(w.size() - 1) + " vertex indices, its count says " +
                                               std::to_string(*count));
                checkTriangleLimit(mesh, *count - 2, file, lineNumber);
                std::vector<std::uint32_t> polygon;
                for (std::size_t c = 1; c <= *count; ++c) {
                    auto index = parseInteger<std::uint32_t>(w[c]);
                    if (!index || *index >= mesh.vertices.size())
                        fail(file, lineNumber, "vertex index " + quotedToken(w[c]) + " is not an integer in [0, " +
                                                   std::to_string(mesh.vertices.size()) + ")");
                    polygon.push_back(*index);
                }
                for (std::size_t c = 1; c + 1 < polygon.size(); ++c)
                    mesh.triangles.push_back({polygon[0], polygon[c], polygon[c + 1]});
            }
        }
        vertexDone = vertexDone || e.name == "vertex";
    }
    if (!haveFaces) fail(file, lineNumber, "no 'element face' in the header");
    if (mesh.triangles.empty()) fail(file, lineNumber, "no faces");
    if (smooth && mesh.normals.empty()) addAreaWeightedNormals(mesh);
    return mesh;
}

std::ifstream openMesh(const std::filesystem::path& file) {
    try {
        regularFileSize(file);  // a FIFO would block, /dev/zero never end
    } catch (const InputFileError& e) {
        throw MeshError(e.what());
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) fail(file, 0, "cannot open the mesh file");
    return in;
}

}  // namespace

Vec3<double> cubeSpherePoint(int face, int i, int j, int n) {
    double u = -1.0 + 2.0 * i / n;
    double v = -1.0 + 2.0 * j / n;
    double s = face % 2 == 0 ? 1.0 : -1.0;
    switch (face / 2) {
        case 0: return {s, u, v};
        case 1: return {v, s, u};
        default: return {u, v, s};
    }
}

Mesh generateCubeSphere(const CubeSphereGenerator& g, bool smooth) {
    Mesh mesh;
    mesh.smooth = smooth;
    mesh.generator = g;
    const int n = g.subdivisions;
    const auto side = static_cast<std::uint32_t>(n + 1);
    for (int face = 0; face < 6; ++face) {
        for (int j = 0; j <= n; ++j) {
            for (int i = 0; i <= n; ++i) {
                Vec3<double> p = cubeSpherePoint(face, i, j, n);
                Vec3<double> q = p / length(p);
                mesh.vertices.push_back(vecCast<float>(g.center + g.radius * q));
                mesh.normals.push_back(vecCast<float>(q));
            }
        }
        const auto base = static_cast<std::uint32_t>(face) * side * side;
        for (std::uint32_t j = 0; j < side - 1; ++j) {
            for (std::uint32_t i = 0; i < side - 1; ++i) {
                std::uint32_t a = base + j * side + i, b = a + 1, c = a + side + 1, d = a + side;
                mesh.triangles.push_back({a, b, c});
                mesh.triangles.push_back({a, c, d});
            }
        }
    }
    if (!smooth) mesh.normals.clear();
    return mesh;
}

Mesh readObj(const std::filesystem::path& file, bool smooth) {
    std::ifstream in = openMesh(file);
    return readObjStream(in, file, smooth);
}

Mesh readPly(const std::filesystem::path& file, bool smooth) {
    std::ifstream in = openMesh(file);
    return readPlyStream(in, file, smooth);
}

Mesh parseObj(const std::string& text, const std::filesystem::path& file, bool smooth) {
    std::istringstream in(text);
    return readObjStream(in, file, smooth);
}

Mesh parsePly(const std::string& text, const std::filesystem::path& file, bool smooth) {
    std::istringstream in(text);
    return readPlyStream(in, file, smooth);
}

}  // namespace shadecheck::render
