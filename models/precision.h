// The floating-point format a model computes in: declared by a plugin's author, taken from a C++
// model's scalar type, or chosen for a built-in model with --precision. Every validator's
// tolerance scales with its unit roundoff u, the largest relative error of one correctly rounded
// operation.
#pragma once

#include <optional>
#include <string_view>

namespace shadecheck {

enum class DeclaredPrecision { Float64, Float32, Float16 };

// What a format is, for the tolerances: its name, its unit roundoff u = 2^-p for p significand
// bits, its smallest positive normal number (below it a format holds fewer significant bits,
// so relative errors there are measured against it) and its largest finite number.
struct FormatFacts {
    const char* name;
    double unitRoundoff;
    double smallestNormal;
    double largestFinite;
};

constexpr FormatFacts formatFacts(DeclaredPrecision p) {
    switch (p) {
        case DeclaredPrecision::Float32: return {"float32", 0x1p-24, 0x1p-126, 0x1.fffffep127};
        case DeclaredPrecision::Float16: return {"float16", 0x1p-11, 0x1p-14, 65504.0};
        case DeclaredPrecision::Float64: break;
    }
    return {"float64", 0x1p-53, 0x1p-1022, 0x1.fffffffffffffp1023};
}

// 2^-53 (binary64), 2^-24 (binary32), 2^-11 (binary16).
constexpr double unitRoundoff(DeclaredPrecision p) { return formatFacts(p).unitRoundoff; }

// 2^-1022, 2^-126, 2^-14.
constexpr double smallestNormal(DeclaredPrecision p) { return formatFacts(p).smallestNormal; }

// 1.8e308, 3.4e38, 65504.
constexpr double largestFinite(DeclaredPrecision p) { return formatFacts(p).largestFinite; }

constexpr const char* toString(DeclaredPrecision p) { return formatFacts(p).name; }

// "float64", "float32" or "float16"; nullopt for anything else.
constexpr std::optional<DeclaredPrecision> parseDeclaredPrecision(std::string_view text) {
    for (DeclaredPrecision p : {DeclaredPrecision::Float64, DeclaredPrecision::Float32, DeclaredPrecision::Float16})
        if (text == toString(p)) return p;
    return std::nullopt;
}

// The precision of scalar type T, by its size: a 2-byte type is float16, float is float32,
// double and wider are float64.
template <typename T>
constexpr DeclaredPrecision precisionOf() {
    if constexpr (sizeof(T) <= 2) return DeclaredPrecision::Float16;
    else if constexpr (sizeof(T) <= sizeof(float)) return DeclaredPrecision::Float32;
    else return DeclaredPrecision::Float64;
}

}  // namespace shadecheck
