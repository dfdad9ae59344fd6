// 2- and 3-component vectors generic over the scalar type (float, double, long double, SIMD batch).
#pragma once

#include <cmath>
#include <ostream>

#include "models/scalar.h"

namespace shadecheck {

template <typename T>
struct Vec2 {
    T x{}, y{};
};

template <typename T>
struct Vec3 {
    T x{}, y{}, z{};

    constexpr Vec3 operator-() const { return {-x, -y, -z}; }
    constexpr Vec3& operator+=(const Vec3& b) { x += b.x; y += b.y; z += b.z; return *this; }
    constexpr Vec3& operator-=(const Vec3& b) { x -= b.x; y -= b.y; z -= b.z; return *this; }
    constexpr Vec3& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }
};

template <typename T>
constexpr Vec3<T> operator+(Vec3<T> a, const Vec3<T>& b) { return a += b; }
template <typename T>
constexpr Vec3<T> operator-(Vec3<T> a, const Vec3<T>& b) { return a -= b; }
template <typename T>
constexpr Vec3<T> operator*(Vec3<T> a, T s) { return a *= s; }
template <typename T>
constexpr Vec3<T> operator*(T s, Vec3<T> a) { return a *= s; }
template <typename T>
constexpr Vec3<T> operator/(const Vec3<T>& a, T s) { return {a.x / s, a.y / s, a.z / s}; }

template <typename T>
constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

template <typename T>
constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

// In a narrow format (binary16, whose smallest normal is 2⁻¹⁴) the squares of a short vector's
// components underflow: a is scaled by its largest component first. Wider formats square as is.
template <typename T>
T length(const Vec3<T>& a) {
    using std::sqrt;
    if constexpr (kNarrowFormat<T>) {
        using std::abs;
        using std::max;
        const T largest = max(abs(a.x), max(abs(a.y), abs(a.z)));
        if (!(largest > T(0))) return largest;
        const Vec3<T> b = a / largest;
        return largest * sqrt(dot(b, b));
    } else {
        return sqrt(dot(a, a));
    }
}

template <typename T>
Vec3<T> normalize(const Vec3<T>& a) { return a / length(a); }

// Converts between scalar types (e.g. double directions into a float model).
template <typename To, typename From>
constexpr Vec3<To> vecCast(const Vec3<From>& v) {
    return {static_cast<To>(v.x), static_cast<To>(v.y), static_cast<To>(v.z)};
}

template <typename T>
std::ostream& operator<<(std::ostream& os, const Vec3<T>& v) {
    return os << '(' << v.x << ", " << v.y << ", " << v.z << ')';
}

}  // namespace shadecheck
