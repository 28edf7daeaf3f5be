#pragma once

#include <array>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "wltcl/core/keypoints/edge_selection.h"

namespace wltcl::core {

using KeyPoints = std::array<Eigen::Vector3d, 8>;

// K1 front-left-bottom, K2 front-right-bottom, K3 rear-right-bottom, K4 rear-left-bottom, then
// K5..K8 the same on top: a ring clockwise seen from above, bottom ring first (13.3).
extern const std::array<const char*, 8> kKeyPointLabels;

// The vehicle frame: x towards the cab (front), z up (world Z), y to the vehicle's left.
struct VehicleAxes {
    Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
    Eigen::Vector3d left = Eigen::Vector3d::UnitY();
    Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
};

// Axes from a longitudinal direction (projected onto the ground) and the side the front is on.
VehicleAxes vehicleAxesFrom(const Eigen::Vector3d& longitudinal, const Eigen::Vector3d& frontHint);

struct LabelledKeyPoints {
    std::optional<KeyPoints> points;
    std::string failure;
};

// Orders the ends of the four lines into K1..K8 in the given vehicle frame: the two lines with
// the higher midpoints are the top, the two further along `left` are the left, and each end is
// front or rear along `forward`. Fails with "degenerate cross-section" when the labels are not
// one line per (top/bottom, left/right) pair.
LabelledKeyPoints labelKeyPoints(const EdgeQuad& edges, const VehicleAxes& axes);

}  // namespace wltcl::core
