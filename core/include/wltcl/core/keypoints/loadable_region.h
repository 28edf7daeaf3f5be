#pragma once

#include <Eigen/Core>

#include "wltcl/core/keypoints/keypoint_labelling.h"

namespace wltcl::core {

// The loadable (stackable) space: the oriented box spanned by the 8 key points (13.4).
struct LoadableRegion {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    double length = 0.0;
    double width = 0.0;
    double height = 0.0;
    double yawDegrees = 0.0;  // of the forward axis about world Z
    double pitchDegrees = 0.0;  // of the forward axis above the horizontal (a sloped bay)
    double volume = 0.0;
};

struct LoadableRegionSettings {
    double inwardMargin = 0.0;        // kept free on every side wall and at both ends
    double maximumStackHeight = 0.0;  // 0: up to the fence top
};

LoadableRegion loadableRegionOf(const KeyPoints& points, const VehicleAxes& axes,
                                const LoadableRegionSettings& settings);

// RMS distance of the key points from the corners of their loadable box: 0 for a perfect box.
double boxResidual(const KeyPoints& points, const LoadableRegion& region, const VehicleAxes& axes);

}  // namespace wltcl::core
