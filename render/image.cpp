#include "render/image.h"

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <new>

namespace shadecheck::render {
namespace {

constexpr std::size_t kHugePage = std::size_t(2) << 20;

bool onHugePages(std::size_t bytes) { return bytes >= kHugePage; }

}  // namespace

void* allocatePixelBytes(std::size_t bytes) {
    if (!onHugePages(bytes)) return ::operator new(bytes);
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (!p) throw std::bad_alloc();
    ::madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without huge pages it is ordinary memory
    return p;
}

void freePixelBytes(void* p, std::size_t bytes) noexcept {
    if (!onHugePages(bytes)) ::operator delete(p);
    else std::free(p);
}

float roundToHalf(float x) {
    if (!std::isfinite(x)) return x;
    const double a = std::abs(double(x));
    if (a >= 65520.0) return std::copysign(INFINITY, x);  // beyond the largest half, 65504
    int exponent = 0;
    std::frexp(a, &exponent);  // a = m·2^exponent, m ∈ [0.5, 1)
    // Half has 10 fraction bits; below 2^-14 the step stays 2^-24 (subnormals).
    const double step = std::ldexp(1.0, std::max(exponent - 1, -14) - 10);
    // a/step is exact (a power-of-two scaling); nearbyint rounds ties to even.
    return float(std::copysign(std::nearbyint(a / step) * step, double(x)));
}

float srgbEncode(float linear) {
    float x = std::clamp(linear, 0.0f, 1.0f);
    return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float encoded) {
    float x = std::clamp(encoded, 0.0f, 1.0f);
    return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

float roundToSrgb8(float x) { return srgbDecode(std::floor(srgbEncode(x) * 255.0f + 0.5f) / 255.0f); }

}  // namespace shadecheck::render
