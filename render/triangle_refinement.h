// A mesh hit refined in double precision, as POV-Ray intersects its triangles in double: the
// Möller-Trumbore root on the stored float vertices and the hit's normal, one formula for a
// double and for a batch of them (RayTracer's single rays, its packets' SIMD kernels).
#pragma once

#include "models/vec.h"

namespace shadecheck::render {

template <typename T>
struct TriangleRoot {
    T t, u, v;  // distance and the barycentrics of the second and third vertices
    decltype(T() < T()) hit;
};

// Möller-Trumbore (1997) for the triangle (a, b, c); a miss, or a near-degenerate triangle, has
// hit false (its other values are then meaningless).
template <typename T>
TriangleRoot<T> triangleRoot(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c, const Vec3<T>& origin,
                             const Vec3<T>& direction) {
    using std::abs;
    const Vec3<T> e1 = b - a;
    const Vec3<T> e2 = c - a;
    const Vec3<T> pv = cross(direction, e2);
    const T det = dot(e1, pv);
    const auto degenerate = abs(det) < T(1e-300);
    const T invDet = T(1.0) / det;  // one division, not three
    const Vec3<T> tv = origin - a;
    const T u = dot(tv, pv) * invDet;
    const Vec3<T> qv = cross(tv, e1);
    const T v = dot(direction, qv) * invDet;
    const T t = dot(e2, qv) * invDet;
    return {t, u, v, !degenerate && u >= T(0.0) && v >= T(0.0) && u + v <= T(1.0) && t > T(0.0)};
}

// a / |a| as one division and three products (normalize divides thrice).
template <typename T>
Vec3<T> unitVector(const Vec3<T>& a) {
    return (T(1.0) / length(a)) * a;
}

// A flat triangle's unit normal.
template <typename T>
Vec3<T> flatNormal(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& c) {
    return unitVector(cross(b - a, c - a));
}

// A smooth triangle's normal at barycentrics (u, v): its unit vertex normals interpolated.
template <typename T>
Vec3<T> smoothNormal(const Vec3<T>& n0, const Vec3<T>& n1, const Vec3<T>& n2, const T& u, const T& v) {
    return unitVector((T(1.0) - u - v) * n0 + u * n1 + v * n2);
}

}  // namespace shadecheck::render
