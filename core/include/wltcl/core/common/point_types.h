#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace wltcl::core {

// The only point type the project uses: metres, and the LiDAR's RSSI (0..255) as intensity
// (0 when a file carries none).
using Point = pcl::PointXYZI;
using Cloud = pcl::PointCloud<Point>;

}  // namespace wltcl::core
