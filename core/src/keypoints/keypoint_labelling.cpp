#include "wltcl/core/keypoints/keypoint_labelling.h"

#include <algorithm>

namespace wltcl::core {
namespace {

// A fence lower than this cannot be told from a thick floor edge.
constexpr double kMinimumLevelGap = 0.05;

}  // namespace

const std::array<const char*, 8> kKeyPointLabels = {
    "front-left-bottom", "front-right-bottom", "rear-right-bottom", "rear-left-bottom",
    "front-left-top",    "front-right-top",    "rear-right-top",    "rear-left-top"};

VehicleAxes vehicleAxesFrom(const Eigen::Vector3d& longitudinal, const Eigen::Vector3d& frontHint) {
    VehicleAxes axes;
    Eigen::Vector3d forward(longitudinal.x(), longitudinal.y(), 0.0);
    if (forward.norm() < 1e-9) forward = Eigen::Vector3d::UnitX();
    forward.normalize();
    if (forward.dot(frontHint) < 0.0) forward = -forward;
    axes.forward = forward;
    axes.up = Eigen::Vector3d::UnitZ();
    axes.left = axes.up.cross(axes.forward);
    return axes;
}

LabelledKeyPoints labelKeyPoints(const EdgeQuad& edges, const VehicleAxes& axes) {
    LabelledKeyPoints result;
    std::array<int, 4> byHeight{0, 1, 2, 3};
    std::stable_sort(byHeight.begin(), byHeight.end(), [&](int a, int b) {
        return edges[a].midpoint().dot(axes.up) < edges[b].midpoint().dot(axes.up);
    });
    // slot: 0 bottom-left, 1 bottom-right, 2 top-left, 3 top-right
    std::array<int, 4> slot{-1, -1, -1, -1};
    for (int level = 0; level < 2; ++level) {
        const int a = byHeight[2 * level];
        const int b = byHeight[2 * level + 1];
        const bool aIsLeft = edges[a].midpoint().dot(axes.left) > edges[b].midpoint().dot(axes.left);
        slot[2 * level] = aIsLeft ? a : b;
        slot[2 * level + 1] = aIsLeft ? b : a;
    }
    // One line per (level, side): both left lines left of the centre line, both right lines
    // right of it, and the top level clearly above the bottom one.
    auto side = [&](int i) { return edges[i].midpoint().dot(axes.left); };
    auto height = [&](int i) { return edges[i].midpoint().dot(axes.up); };
    const double centre = 0.25 * (side(0) + side(1) + side(2) + side(3));
    const bool sidesSplit = side(slot[0]) > centre && side(slot[2]) > centre &&
                            side(slot[1]) < centre && side(slot[3]) < centre;
    const bool levelsSplit = std::min(height(slot[2]), height(slot[3])) >
                             std::max(height(slot[0]), height(slot[1])) + kMinimumLevelGap;
    if (!sidesSplit || !levelsSplit) {
        result.failure = "degenerate cross-section";
        return result;
    }
    auto frontEnd = [&](int i) {
        const auto& line = edges[i];
        return line.start.dot(axes.forward) > line.end.dot(axes.forward) ? line.start : line.end;
    };
    auto rearEnd = [&](int i) {
        const auto& line = edges[i];
        return line.start.dot(axes.forward) > line.end.dot(axes.forward) ? line.end : line.start;
    };
    KeyPoints points;
    points[0] = frontEnd(slot[0]);
    points[1] = frontEnd(slot[1]);
    points[2] = rearEnd(slot[1]);
    points[3] = rearEnd(slot[0]);
    points[4] = frontEnd(slot[2]);
    points[5] = frontEnd(slot[3]);
    points[6] = rearEnd(slot[3]);
    points[7] = rearEnd(slot[2]);
    for (const auto& p : points)
        if (!p.allFinite()) {
            result.failure = "non-finite key point";
            return result;
        }
    result.points = points;
    return result;
}

}  // namespace wltcl::core
