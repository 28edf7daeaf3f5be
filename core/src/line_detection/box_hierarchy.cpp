#include "wltcl/core/line_detection/box_hierarchy.h"

#include <algorithm>

namespace wltcl::core {
namespace {

// Squared distance from a point to an axis-aligned box (0 inside).
float squaredDistanceToBox(const Eigen::Vector3f& point, const Eigen::Vector3f& lowest, const Eigen::Vector3f& highest) {
    const Eigen::Vector3f below = (lowest - point).cwiseMax(0.0f);
    const Eigen::Vector3f above = (point - highest).cwiseMax(0.0f);
    return (below + above).squaredNorm();
}

}  // namespace

BoxHierarchy::BoxHierarchy(const PointList& points) : points_(points) {
    if (points.empty()) return;
    std::vector<Box> leaves((points.size() + kLeafPoints - 1) / kLeafPoints);
    for (std::size_t leaf = 0; leaf < leaves.size(); ++leaf) {
        const std::size_t begin = leaf * kLeafPoints, end = std::min(points.size(), begin + kLeafPoints);
        Box box{points[begin], points[begin]};
        for (std::size_t i = begin + 1; i < end; ++i) {
            box.lowest = box.lowest.cwiseMin(points[i]);
            box.highest = box.highest.cwiseMax(points[i]);
        }
        leaves[leaf] = box;
    }
    levels_.push_back(std::move(leaves));
    while (levels_.back().size() > 1) {
        const std::vector<Box>& below = levels_.back();
        std::vector<Box> level((below.size() + kFanOut - 1) / kFanOut);
        for (std::size_t node = 0; node < level.size(); ++node) {
            const std::size_t begin = node * kFanOut, end = std::min(below.size(), begin + kFanOut);
            Box box = below[begin];
            for (std::size_t child = begin + 1; child < end; ++child) {
                box.lowest = box.lowest.cwiseMin(below[child].lowest);
                box.highest = box.highest.cwiseMax(below[child].highest);
            }
            level[node] = box;
        }
        levels_.push_back(std::move(level));
    }
}

void BoxHierarchy::collectWithin(const Eigen::Vector3f& centre, float radius, PointArray<std::uint32_t>& found) const {
    if (levels_.empty()) return;
    visit(levels_.size() - 1, 0, centre, radius * radius, found);
}

void BoxHierarchy::visit(std::size_t level, std::size_t node, const Eigen::Vector3f& centre, float squaredRadius,
                         PointArray<std::uint32_t>& found) const {
    const Box& box = levels_[level][node];
    if (squaredDistanceToBox(centre, box.lowest, box.highest) > squaredRadius) return;
    if (level == 0) {
        const std::size_t begin = node * kLeafPoints, end = std::min(points_.size(), begin + kLeafPoints);
        // Branch-free append: about half of a visited leaf is usually inside.
        std::size_t size = found.size();
        found.resize(size + (end - begin));
        std::uint32_t* out = found.data();
        for (std::size_t i = begin; i < end; ++i) {
            out[size] = static_cast<std::uint32_t>(i);
            size += (points_[i] - centre).squaredNorm() <= squaredRadius ? 1 : 0;
        }
        found.resize(size);
        return;
    }
    const std::size_t begin = node * kFanOut, end = std::min(levels_[level - 1].size(), begin + kFanOut);
    for (std::size_t child = begin; child < end; ++child) visit(level - 1, child, centre, squaredRadius, found);
}

float BoxHierarchy::leafDiagonal(std::size_t point) const {
    const Box& box = levels_[0][point / kLeafPoints];
    return (box.highest - box.lowest).norm();
}

}  // namespace wltcl::core
