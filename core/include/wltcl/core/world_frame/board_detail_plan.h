#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/measurement/measurement_model.h"
#include "wltcl/core/world_frame/site_file.h"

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

// The Locate truck sweep from the site (issue 14): the platform angles whose scan planes cross
// the parking area up to the crop ceiling, widened by a margin, as one window. The whole half
// turn when the scanner stands over the area or the window runs across 0/180 deg.
PlatformWindow parkingAreaWindow(const Site& site, const LidarMounting& mounting, double marginDegrees = 2.0);

}  // namespace wltcl::core
