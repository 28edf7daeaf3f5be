#include "wltcl/core/geometry/cloud_transform.h"

#include <pcl/common/transforms.h>

namespace wltcl::core {

Cloud transformCloud(const Cloud& cloud, const Eigen::Isometry3d& pose) {
    Cloud moved;
    pcl::transformPointCloud(cloud, moved, pose.matrix());
    return moved;
}

}  // namespace wltcl::core
