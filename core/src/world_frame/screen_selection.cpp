#include "wltcl/core/world_frame/screen_selection.h"

namespace wltcl::core {
namespace {

Eigen::Vector4d normalised(const Eigen::Vector4d& plane) { return plane / plane.head<3>().norm(); }

}  // namespace

SelectionRegion frustumFromScreen(const Eigen::Matrix4d& m, const ScreenRectangle& r) {
    const Eigen::Vector4d x = m.row(0).transpose(), y = m.row(1).transpose(), z = m.row(2).transpose(),
                          w = m.row(3).transpose();
    // Clip coordinate c over w within [a, b]: c - a w >= 0 and b w - c >= 0.
    return SelectionRegion::frustum({normalised(x - r.left * w), normalised(r.right * w - x),
                                     normalised(y - r.bottom * w), normalised(r.top * w - y),
                                     normalised(z - r.nearDepth * w), normalised(r.farDepth * w - z)});
}

Eigen::Vector4d projectToScreen(const Eigen::Matrix4d& m, const Eigen::Vector3d& point) {
    const Eigen::Vector4d clip = m * point.homogeneous();
    return {clip.x() / clip.w(), clip.y() / clip.w(), clip.z() / clip.w(), clip.w()};
}

SelectionRegion limitDepth(const SelectionRegion& frustum, const Eigen::Vector3d& eye, const Eigen::Vector3d& direction, double depth) {
    const Eigen::Vector3d d = direction.normalized();
    SelectionRegion limited = frustum;
    // Inside when d.(p - eye) <= depth, written as n.p + w >= 0.
    limited.planes.emplace_back(-d.x(), -d.y(), -d.z(), d.dot(eye) + depth);
    return limited;
}

}  // namespace wltcl::core
