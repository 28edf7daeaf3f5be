#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wltcl::core {

// Where the operator says a reflective board is: an axis-aligned box in the platform frame, or
// the frustum of a rubber-band selection in the 3-D view (planes n.p + d >= 0 inside, as the GUI
// computes them from the camera).
struct SelectionRegion {
    enum class Kind { Box, Frustum } kind = Kind::Box;
    Eigen::Vector3d low = Eigen::Vector3d::Zero();
    Eigen::Vector3d high = Eigen::Vector3d::Zero();
    std::vector<Eigen::Vector4d> planes;

    static SelectionRegion box(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        SelectionRegion region;
        region.low = a.cwiseMin(b);
        region.high = a.cwiseMax(b);
        return region;
    }
    static SelectionRegion frustum(std::vector<Eigen::Vector4d> insidePlanes) {
        SelectionRegion region;
        region.kind = Kind::Frustum;
        region.planes = std::move(insidePlanes);
        return region;
    }

    bool contains(const Eigen::Vector3d& p) const {
        if (kind == Kind::Box)
            return (p.array() >= low.array()).all() && (p.array() <= high.array()).all();
        for (const auto& plane : planes)
            if (plane.head<3>().dot(p) + plane.w() < 0.0) return false;
        return true;
    }
};

// The same region seen from another frame: `newFromOld` maps its points. A box becomes the
// frustum of its six faces, since a turned box is no longer axis-aligned.
SelectionRegion transformRegion(const SelectionRegion& region, const Eigen::Isometry3d& newFromOld);

}  // namespace wltcl::core
