#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace wltcl::core {

// The q-quantile (0..1) of values by rank, reordering them (nth_element, linear time). values
// must not be empty.
inline double quantile(std::vector<double>& values, double q) {
    const auto rank = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank), values.end());
    return values[rank];
}

}  // namespace wltcl::core
