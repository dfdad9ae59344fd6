// A linear RGB float image in memory, and the binary16 rounding POV-Ray's half EXR applies.
// Files are in image_io.h (kept apart: OpenImageIO costs ~0.7 s of start-up per process).
#pragma once

#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "models/rgb.h"

namespace shadecheck::render {

// Pixel storage: large blocks on 2 MiB boundaries with transparent huge pages requested (Linux
// madvise), so a 1024² image takes a handful of page faults instead of thousands; small ones from
// the heap. Release with the same byte count.
void* allocatePixelBytes(std::size_t bytes);
void freePixelBytes(void* p, std::size_t bytes) noexcept;

// An allocator whose value-initialisation leaves the values unset (resize(n) does not zero-fill):
// a renderer that writes every pixel once skips a pass over the whole image.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
    template <typename U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    DefaultInitAllocator() = default;
    template <typename U>
    DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocatePixelBytes(n * sizeof(T))); }
    void deallocate(T* p, std::size_t n) noexcept { freePixelBytes(p, n * sizeof(T)); }
    template <typename U>
    void construct(U* p) noexcept {
        ::new (static_cast<void*>(p)) U;
    }
    template <typename U, typename... Args>
    void construct(U* p, Args&&... args) {
        std::construct_at(p, std::forward<Args>(args)...);
    }
};

// How an image file held its pixels: linear floats (EXR, rounded to half by POV-Ray) or 8-bit
// sRGB codes (PNG). A comparison rounds our render the same way before it compares.
enum class PixelStorage { LinearHalf, Srgb8 };

struct Image {
    int width = 0, height = 0;
    std::vector<float, DefaultInitAllocator<float>> pixels;  // RGB, row 0 at the top
    PixelStorage storage = PixelStorage::LinearHalf;  // of the file it was read from

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * h * 3, 0.0f) {}

    // Unset pixel values, for a caller that then writes every pixel.
    static Image uninitialised(int w, int h) {
        Image image;
        image.width = w;
        image.height = h;
        image.pixels.resize(std::size_t(w) * h * 3);
        return image;
    }

    float* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * 3]; }
    const float* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * 3]; }
};

// IEEE binary16 rounding (round to nearest even), returned as float: how POV-Ray's EXR stores x.
float roundToHalf(float x);

// The sRGB transfer function (IEC 61966-2-1) and its inverse, on [0, 1].
float srgbEncode(float linear);
float srgbDecode(float encoded);

// Linear x as an 8-bit sRGB code would hold it: encoded, rounded to the nearest of 255 steps,
// decoded.
float roundToSrgb8(float x);

}  // namespace shadecheck::render
