#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// A closed body (box van) seen from one side with its roof out of sight: box vans of 3.3-4 m
// stand as tall as the scanner or taller, so the roof shows no plane and no pair of top edges.
// What the scanner does see is the near side wall, whole, and the front face above the cab or
// the rear doors. The near wall gives the near side, the top, the bottom and the ends; an end
// face gives the width. Sides are along `left`, ends along `forward` (the vehicle's frame).
struct SideWallBody {
    double nearSide = 0, farSide = 0, bottom = 0, top = 0, rear = 0, front = 0;
    std::string widthEvidence;  // which end face gave the width, or the prior
    bool widthFromPrior = false;  // a typical width, no end face in sight
};

std::optional<SideWallBody> fitSideWallBody(const std::vector<DetectedPlane>& planes,
                                            const PointList& points, const Eigen::Vector3d& forward,
                                            const Eigen::Vector3d& left, std::string& failure);

}  // namespace wltcl::core
