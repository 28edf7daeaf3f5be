#pragma once

#include <cstdint>
#include <vector>

#include "wltcl/core/common/point_array.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// A bounding-box hierarchy over points in Z-order, for radius queries.
//
// Z-order puts points that are close in space close in the array, so runs of consecutive
// points already are compact clusters: leaves are runs of kLeafPoints points and every node
// is a run of kFanOut consecutive nodes of the level below. Building it is one pass over the
// points (no sorting, no splitting), a small fraction of building a kd-tree. Points in any
// other order give the same answers, only more slowly.
class BoxHierarchy {
public:
    static constexpr std::size_t kLeafPoints = 32;
    static constexpr std::size_t kFanOut = 8;

    explicit BoxHierarchy(const PointList& points);

    // Appends to `found` the index of every point within `radius` of `centre` (distance
    // <= radius), in no particular order.
    void collectWithin(const Eigen::Vector3f& centre, float radius, PointArray<std::uint32_t>& found) const;

    // The axis-aligned box of the leaf holding `point`: its diagonal bounds the distance from the
    // point to the leaf's other points.
    float leafDiagonal(std::size_t point) const;

private:
    struct Box {
        Eigen::Vector3f lowest, highest;
    };
    void visit(std::size_t level, std::size_t node, const Eigen::Vector3f& centre, float squaredRadius,
               PointArray<std::uint32_t>& found) const;

    const PointList& points_;
    std::vector<std::vector<Box>> levels_;  // levels_[0]: leaves; the last level has one box
};

}  // namespace wltcl::core
