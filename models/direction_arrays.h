// Directions as three arrays (structure of arrays): the layout batch evaluation streams.
#pragma once

#include <cstddef>

#include "models/vec.h"

namespace shadecheck {

template <typename T>
struct DirectionArrays {
    const T* x;
    const T* y;
    const T* z;

    template <class Batch>
    Vec3<Batch> loadAligned(std::size_t i) const {
        return {Batch::load_aligned(x + i), Batch::load_aligned(y + i), Batch::load_aligned(z + i)};
    }
};

// Colours as three arrays, where a batch evaluation writes all three channels.
template <typename T>
struct ChannelArrays {
    T* r;
    T* g;
    T* b;
};

}  // namespace shadecheck
