#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/measurement/measurement_model.h"

namespace wltcl::core {

// A stretch of platform angles, degrees within the platform's 0-180.
struct PlatformWindow {
    double startDegrees = 0.0;
    double endDegrees = 0.0;
    double span() const { return endDegrees - startDegrees; }
};

// The board detail sweep of the site step: the platform angles at which the LiDAR's scan plane
// (mounted as `mounting` says) crosses each box around a board (platform frame), widened by a
// margin and merged where they overlap. A box the plane crosses on both sides of 0/180 deg (the
// same plane) gives two windows. Sweeping only these, slowly and with the sensor at its finest
// resolution, puts many more points on far boards than the standard sweep in a fraction of its
// time.
std::vector<PlatformWindow> boardDetailWindows(const std::vector<Eigen::AlignedBox3d>& boxes, const LidarMounting& mounting,
                                               double marginDegrees = 0.5);

}  // namespace wltcl::core
