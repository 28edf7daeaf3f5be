#pragma once

#include <Eigen/Geometry>

#include "wltcl/core/common/point_types.h"

namespace wltcl::core {

// The cloud moved by `pose` (intensities kept): pcl::transformPointCloud, in double precision.
Cloud transformCloud(const Cloud& cloud, const Eigen::Isometry3d& pose);

}  // namespace wltcl::core
