#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

SelectionRegion transformRegion(const SelectionRegion& region, const Eigen::Isometry3d& newFromOld) {
    std::vector<Eigen::Vector4d> planes = region.planes;
    if (region.kind == SelectionRegion::Kind::Box) {
        planes.clear();
        for (int axis = 0; axis < 3; ++axis) {
            Eigen::Vector4d lower = Eigen::Vector4d::Zero(), upper = Eigen::Vector4d::Zero();
            lower[axis] = 1.0, lower.w() = -region.low[axis];    // x >= low
            upper[axis] = -1.0, upper.w() = region.high[axis];   // x <= high
            planes.push_back(lower);
            planes.push_back(upper);
        }
    }
    // n.p + d >= 0 with p = R^T (q - t): (R n).q + d - (R n).t >= 0.
    for (auto& plane : planes) {
        const Eigen::Vector3d normal = newFromOld.linear() * plane.head<3>();
        plane = Eigen::Vector4d(normal.x(), normal.y(), normal.z(), plane.w() - normal.dot(newFromOld.translation()));
    }
    return SelectionRegion::frustum(std::move(planes));
}

}  // namespace wltcl::core
