#include "wltcl/core/world_frame/parking_area.h"

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl/filters/crop_box.h>

namespace wltcl::core {

Cloud cropToParkingArea(const Cloud& platformCloud, const Eigen::Isometry3d& worldFromPlatform,
                        const ParkingArea& area, std::vector<int>& keptIndices) {
    Cloud::Ptr world(new Cloud);
    pcl::transformPointCloud(platformCloud, *world, worldFromPlatform.matrix().cast<float>());
    pcl::CropBox<Point> crop;
    crop.setInputCloud(world);
    crop.setMin(Eigen::Vector4f(0.0f, 0.0f, static_cast<float>(area.lowest), 1.0f));
    crop.setMax(Eigen::Vector4f(static_cast<float>(area.length), static_cast<float>(area.width),
                                static_cast<float>(area.highest), 1.0f));
    pcl::Indices kept;
    crop.filter(kept);
    Cloud vehicle;
    pcl::copyPointCloud(*world, kept, vehicle);
    keptIndices.assign(kept.begin(), kept.end());
    return vehicle;
}

Cloud cropToParkingArea(const Cloud& platformCloud, const Eigen::Isometry3d& worldFromPlatform,
                        const ParkingArea& area) {
    std::vector<int> unused;
    return cropToParkingArea(platformCloud, worldFromPlatform, area, unused);
}

}  // namespace wltcl::core
