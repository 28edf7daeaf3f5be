#include "wltcl/core/keypoints/loadable_region.h"

#include <algorithm>
#include <cmath>

namespace wltcl::core {

LoadableRegion loadableRegionOf(const KeyPoints& k, const VehicleAxes& axes,
                                const LoadableRegionSettings& settings) {
    LoadableRegion region;
    for (const auto& p : k) region.centre += p;
    region.centre /= 8.0;
    region.length = 0.25 * ((k[0] - k[3]).norm() + (k[1] - k[2]).norm() + (k[4] - k[7]).norm() +
                            (k[5] - k[6]).norm());
    region.width = 0.25 * ((k[0] - k[1]).norm() + (k[3] - k[2]).norm() + (k[4] - k[5]).norm() +
                           (k[7] - k[6]).norm());
    const double bottom = 0.25 * (k[0].z() + k[1].z() + k[2].z() + k[3].z());
    const double top = 0.25 * (k[4].z() + k[5].z() + k[6].z() + k[7].z());
    region.height = top - bottom;

    region.length = std::max(0.0, region.length - 2.0 * settings.inwardMargin);
    region.width = std::max(0.0, region.width - 2.0 * settings.inwardMargin);
    if (settings.maximumStackHeight > 0.0 && region.height > settings.maximumStackHeight) {
        region.centre.z() = bottom + 0.5 * settings.maximumStackHeight;
        region.height = settings.maximumStackHeight;
    }
    region.yawDegrees = std::atan2(axes.forward.y(), axes.forward.x()) * 180.0 / M_PI;
    region.volume = region.length * region.width * region.height;
    return region;
}

double boxResidual(const KeyPoints& k, const LoadableRegion& region, const VehicleAxes& axes) {
    // Corner signs in K1..K8 order: (forward, left, up).
    static const int signs[8][3] = {{1, 1, -1},  {1, -1, -1}, {-1, -1, -1}, {-1, 1, -1},
                                    {1, 1, 1},   {1, -1, 1},  {-1, -1, 1},  {-1, 1, 1}};
    double sum = 0.0;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d corner = region.centre +
                                       0.5 * signs[i][0] * region.length * axes.forward +
                                       0.5 * signs[i][1] * region.width * axes.left +
                                       0.5 * signs[i][2] * region.height * axes.up;
        sum += (k[static_cast<std::size_t>(i)] - corner).squaredNorm();
    }
    return std::sqrt(sum / 8.0);
}

}  // namespace wltcl::core
