#pragma once

#include <cstdint>
#include <functional>

#include "wltcl/core/line_detection/box_hierarchy.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// One point's k nearest neighbours: indices sorted by squared distance (ties: lower index
// first), the point itself first. `found` is k unless the cloud has fewer points.
struct NeighbourRow {
    std::size_t point = 0;
    const std::uint32_t* indices = nullptr;
    const float* squaredDistances = nullptr;
    int found = 0;
};

// Exact k-nearest-neighbour search for every point of a cloud (algorithm.md section 3).
//
// The points should be in Z-order (prepareInput sorts them), so consecutive points are close
// and have neighbourhoods of about the same size. Runs of consecutive points are searched as a
// group: one radius query on a BoxHierarchy collects every point within the previous point's
// neighbourhood radius (with room to spare) of any member, and each member takes its k nearest
// from that shared list by a flat distance loop and a branch-free rank count. A member whose
// neighbourhood reaches past the list gets a search of its own. Any point order gives the same,
// exact answer; Z-order only makes it fast.
class NearestNeighbourSearch {
public:
    NearestNeighbourSearch(const PointList& points, int k);

    int k() const { return k_; }

    // Searches points [begin, end) in order and calls `visit` once per point, in order. The row
    // is valid during the call only. Thread-safe: ranges may be searched in parallel.
    void searchRange(std::size_t begin, std::size_t end,
                     const std::function<void(const NeighbourRow&)>& visit) const;

private:
    const PointList& points_;
    int k_;
    BoxHierarchy boxes_;
};

}  // namespace wltcl::core
