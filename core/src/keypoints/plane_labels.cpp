#include "wltcl/core/keypoints/plane_labels.h"

#include <cmath>

namespace wltcl::core {

std::vector<int> planeLabels(const Cloud& cloud, const std::vector<DetectedPlane>& planes, double tolerance) {
    std::vector<int> labels(cloud.size(), -1);
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3d p = cloud[i].getVector3fMap().cast<double>();
        double nearest = tolerance;
        for (std::size_t k = 0; k < planes.size(); ++k) {
            const DetectedPlane& plane = planes[k];
            const double off = std::abs(plane.normal.dot(p - plane.centroid));
            if (off >= nearest) continue;
            const Eigen::Vector3d across = plane.normal.cross(plane.principalAxis).normalized();
            const Eigen::Vector3d fromCentre = p - plane.extentCentre;
            if (std::abs(fromCentre.dot(plane.principalAxis)) > 0.5 * plane.length + tolerance) continue;
            if (std::abs(fromCentre.dot(across)) > 0.5 * plane.width + tolerance) continue;
            nearest = off;
            labels[i] = static_cast<int>(k);
        }
    }
    return labels;
}

}  // namespace wltcl::core
