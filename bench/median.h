// The median of repeated timings: the figure every benchmark here quotes (robust to the outliers a
// shared machine produces).
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace shadecheck::bench {

inline double median(std::vector<double> values) {
    if (values.empty()) throw std::invalid_argument("median of no values");
    const std::size_t mid = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
    const double upper = values[mid];
    if (values.size() % 2 == 1) return upper;
    const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
    return 0.5 * (lower + upper);
}

}  // namespace shadecheck::bench
