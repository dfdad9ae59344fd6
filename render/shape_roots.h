// Where a ray meets each analytic shape, as POV-Ray 3.7 computes it in double precision
// (backend/shape/spheres.cpp, planes.cpp, boxes.cpp): the one definition that Embree's user
// geometry, the BVH-free shape list and its SIMD kernels all evaluate.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "render/camera.h"

namespace shadecheck::render {

// POV-Ray 3.7 constants (backend/configbackend.h): per-shape minimum and maximum roots and the
// degeneracy threshold.
inline constexpr double kDepthTolerance = 1e-6;
inline constexpr double kMaxDistance = 1e7;
inline constexpr double kShapeEpsilon = 1e-10;

struct SphereShape {
    Vec3d center;
    double radius = 1.0;
};

// normal·P = distance.
struct PlaneShape {
    Vec3d normal;
    double distance = 0.0;
};

struct BoxShape {
    Vec3d lower, upper;  // corners sorted per axis
};

inline SphereShape sphereOf(const Object& o) { return {o.center, o.radius}; }
inline PlaneShape planeOf(const Object& o) { return {o.normal, o.distance}; }
inline BoxShape boxOf(const Object& o) {
    return {
        {std::min(o.corner1.x, o.corner2.x), std::min(o.corner1.y, o.corner2.y), std::min(o.corner1.z, o.corner2.z)},
        {std::max(o.corner1.x, o.corner2.x), std::max(o.corner1.y, o.corner2.y), std::max(o.corner1.z, o.corner2.z)}};
}

// Roots of a shape along a ray, nearest first, with their normals; at most two.
struct Roots {
    int count = 0;
    double t[2]{};
    Vec3d normal[2];
    void add(double depth, const Vec3d& n) {
        if (depth > kDepthTolerance && depth < kMaxDistance) {
            t[count] = depth;
            normal[count] = n;
            ++count;
        }
    }
};

// The sphere's outward unit normal at the root `depth` (spheres.cpp: (P − centre)/radius).
inline Vec3d sphereNormal(const SphereShape& s, const Ray& ray, double depth) {
    return (ray.origin + depth * ray.direction - s.center) / s.radius;
}

// POV-Ray's Sphere::Intersect.
inline Roots sphereRoots(const SphereShape& s, const Ray& ray) {
    Roots roots;
    const Vec3d oc = s.center - ray.origin;
    const double ocSquared = dot(oc, oc);
    const double tClosest = dot(oc, ray.direction);
    const double r2 = s.radius * s.radius;
    if (ocSquared >= r2 && tClosest < kShapeEpsilon) return roots;
    const double halfChord2 = r2 - ocSquared + tClosest * tClosest;
    if (!(halfChord2 > kShapeEpsilon)) return roots;
    const double halfChord = std::sqrt(halfChord2);
    for (double depth : {tClosest - halfChord, tClosest + halfChord}) roots.add(depth, sphereNormal(s, ray, depth));
    return roots;
}

// POV-Ray's Plane::Intersect. The root, or +∞ for none.
inline double planeDepth(const PlaneShape& p, const Ray& ray) {
    const double nd = dot(p.normal, ray.direction);
    if (std::abs(nd) < kShapeEpsilon) return std::numeric_limits<double>::infinity();
    const double depth = (p.distance - dot(p.normal, ray.origin)) / nd;
    return depth >= kDepthTolerance && depth <= kMaxDistance ? depth : std::numeric_limits<double>::infinity();
}

// POV-Ray's Box::Intersect: slabs, entering and leaving faces.
inline Roots boxRoots(const BoxShape& b, const Ray& ray) {
    Roots roots;
    double tEnter = -std::numeric_limits<double>::infinity();
    double tLeave = std::numeric_limits<double>::infinity();
    Vec3d nEnter, nLeave;
    const double o[3] = {ray.origin.x, ray.origin.y, ray.origin.z};
    const double d[3] = {ray.direction.x, ray.direction.y, ray.direction.z};
    const double lo[3] = {b.lower.x, b.lower.y, b.lower.z};
    const double hi[3] = {b.upper.x, b.upper.y, b.upper.z};
    for (int axis = 0; axis < 3; ++axis) {
        if (std::abs(d[axis]) < kShapeEpsilon) {
            if (o[axis] < lo[axis] || o[axis] > hi[axis]) return roots;
            continue;
        }
        double t1 = (lo[axis] - o[axis]) / d[axis];
        double t2 = (hi[axis] - o[axis]) / d[axis];
        double sign1 = -1.0, sign2 = 1.0;  // faces at the lower and upper corner
        if (t1 > t2) {
            std::swap(t1, t2);
            std::swap(sign1, sign2);
        }
        if (t1 > tEnter) {
            tEnter = t1;
            nEnter = Vec3d{};
            (axis == 0 ? nEnter.x : axis == 1 ? nEnter.y : nEnter.z) = sign1;
        }
        if (t2 < tLeave) {
            tLeave = t2;
            nLeave = Vec3d{};
            (axis == 0 ? nLeave.x : axis == 1 ? nLeave.y : nLeave.z) = sign2;
        }
        if (tEnter > tLeave) return roots;
    }
    if (tLeave < kDepthTolerance) return roots;
    roots.add(tEnter, nEnter);
    roots.add(tLeave, nLeave);
    return roots;
}

}  // namespace shadecheck::render
