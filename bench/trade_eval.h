// Error and time of one way of evaluating a BRDF, for the trade runner's evaluation axes: the
// maximum relative error (and in float ULPs) over a direction grid that reaches grazing angles,
// against a long double reference, and the median time per evaluation over random directions
// streamed from memory.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "bench/trade.h"
#include "models/vec.h"

namespace shadecheck::trade {

// Direction pairs as six arrays (structure of arrays), each aligned to 64 bytes.
template <typename T>
struct SoaView {
    const T *wix, *wiy, *wiz, *wox, *woy, *woz;
};

// Direction pairs exact in float (so every precision and every kernel sees the same inputs), held
// in long double for the reference.
struct DirectionPairs {
    std::vector<Vec3<long double>> wi, wo;
    std::size_t size() const { return wi.size(); }
};

// Every pair of grid directions: θ from 0° to 89.99° (10 values quick, 14 full), φ in 45° steps.
DirectionPairs gridPairs(TradeSize size);
// n pairs (a multiple of 16) uniform on the upper hemisphere from a fixed seed.
DirectionPairs randomPairs(std::size_t n);

// The six arrays of `pairs` in type T, in one 64-byte aligned block, padded to a multiple of 16
// and staggered by 64 bytes so no two arrays alias modulo 4 KiB (performance-notes.md).
template <typename T>
class SoaPairs {
public:
    explicit SoaPairs(const DirectionPairs& pairs)
        : n_(pairs.size()), stride_((pairs.size() + 15) / 16 * 16 + 64 / sizeof(T)),
          block_(static_cast<T*>(::operator new(6 * stride_ * sizeof(T), std::align_val_t(64)))) {
        for (std::size_t k = 0; k < 6 * stride_; ++k) block_.get()[k] = T(0);
        for (std::size_t i = 0; i < n_; ++i) {
            const Vec3<long double>& a = pairs.wi[i];
            const Vec3<long double>& b = pairs.wo[i];
            const long double values[6] = {a.x, a.y, a.z, b.x, b.y, b.z};
            for (std::size_t c = 0; c < 6; ++c) block_.get()[c * stride_ + i] = static_cast<T>(values[c]);
        }
    }
    SoaView<T> view() const {
        const T* p = block_.get();
        return {p, p + stride_, p + 2 * stride_, p + 3 * stride_, p + 4 * stride_, p + 5 * stride_};
    }
    std::size_t size() const { return n_; }
    std::size_t paddedSize() const { return (n_ + 15) / 16 * 16; }

private:
    struct Free {
        void operator()(T* p) const { ::operator delete(p, std::align_val_t(64)); }
    };
    std::size_t n_, stride_;
    std::unique_ptr<T, Free> block_;
};

// A 64-byte aligned output array.
template <typename T>
class AlignedArray {
public:
    explicit AlignedArray(std::size_t n)
        : data_(static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)))) {
        for (std::size_t k = 0; k < n; ++k) data_.get()[k] = T(0);
    }
    T* data() { return data_.get(); }
    const T& operator[](std::size_t k) const { return data_.get()[k]; }

private:
    struct Free {
        void operator()(T* p) const { ::operator delete(p, std::align_val_t(64)); }
    };
    std::unique_ptr<T, Free> data_;
};

// Evaluates n pairs (n a multiple of 16) into out.
template <typename T>
using EvalKernel = std::function<void(const SoaView<T>&, T*, std::size_t)>;

using ReferenceFunction = std::function<long double(const Vec3<long double>&, const Vec3<long double>&)>;

// The inputs and reference values an evaluation axis shares among its variants.
struct EvalBench {
    DirectionPairs grid, timed;
    std::vector<long double> gridReference;
    std::vector<long double> timedReference;  // at every kCheckStride-th timed pair
    int repeats = 9;

    EvalBench(TradeSize size, const ReferenceFunction& reference);
};

// Relative error is |x − r| / max(|r|, kRelativeFloor): below 1e-30 a BRDF value is far under
// anything an image shows, and float's normal range (1.2e-38) or flush-to-zero decides it.
inline constexpr long double kRelativeFloor = 1e-30L;
inline constexpr std::size_t kCheckStride = 61;

struct ErrorFigures {
    double maxRelative = 0.0, maxUlps = 0.0, rmsRelative = 0.0;
    std::size_t worst = 0;
};

// Errors of values[i] against reference[i]; ULPs are float ULPs at the reference value (floored
// like the relative error). A non-finite value counts as an infinite error.
ErrorFigures errorFigures(const std::vector<long double>& values, const std::vector<long double>& reference);

std::string describePair(const Vec3<long double>& wi, const Vec3<long double>& wo);

// Measures one variant: the kernel on the grid (error), then timed on the random pairs, whose
// results are checked against the reference at every kCheckStride-th pair.
template <typename T>
TradeVariant measureEval(const std::string& name, const EvalBench& bench, const EvalKernel<T>& kernel);

// A scalar kernel from a model instantiated with T: out[i] = green channel of eval(wi, wo).
template <typename Model>
EvalKernel<typename Model::Scalar> scalarKernel(Model model) {
    using T = typename Model::Scalar;
    return [model](const SoaView<T>& in, T* out, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = model.eval({in.wix[i], in.wiy[i], in.wiz[i]}, {in.wox[i], in.woy[i], in.woz[i]}).g;
    };
}

}  // namespace shadecheck::trade
