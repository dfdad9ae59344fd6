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

}  // namespace shadecheck::render
