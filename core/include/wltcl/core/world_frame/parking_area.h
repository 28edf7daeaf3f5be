#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/common/point_types.h"

namespace wltcl::core {

// The parking-area crop M_P in the world frame (algorithm.md section 19).
struct ParkingArea {
    double length = 0.0;   // X_max
    double width = 0.0;    // Y_max
    double lowest = 0.3;   // Z_min: above the ground
    double highest = 4.0;  // Z_max
};

// Transforms the platform-frame scene into the world frame and keeps the points inside the
// parking area: the vehicle cloud.
Cloud cropToParkingArea(const Cloud& platformCloud, const Eigen::Isometry3d& worldFromPlatform,
                        const ParkingArea& area);

// The same, and where each kept point was in `platformCloud`: a vehicle point traced back to
// the scan line that made it.
Cloud cropToParkingArea(const Cloud& platformCloud, const Eigen::Isometry3d& worldFromPlatform,
                        const ParkingArea& area, std::vector<int>& keptIndices);

}  // namespace wltcl::core
