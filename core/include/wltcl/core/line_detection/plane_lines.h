#pragma once

#include <vector>

#include <Eigen/Core>

#include "wltcl/core/geometry/line_segment.h"
#include "wltcl/core/line_detection/region_growing.h"

namespace wltcl::core {

// A detected plane and the 3-D segments along its outline, grouped by contour in contour order.
struct PlaneLines {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d axisX = Eigen::Vector3d::UnitX();  // principal direction in the plane
    Eigen::Vector3d axisY = Eigen::Vector3d::UnitY();
    double cellSize = 0.0;  // g, also the plane scale s_k
    double extentX = 0.0;   // size of the point set along axisX and axisY, metres
    double extentY = 0.0;
    Eigen::Vector3d extentCentre = Eigen::Vector3d::Zero();  // centre of that rectangle: the
                                                             // centroid leans to the dense side
    std::size_t pointCount = 0;
    std::vector<std::vector<LineSegment>> contours;
};

// Largest raster we build for one plane; a bigger plane is rasterised with coarser cells.
inline constexpr double kMaxPlanePixels = 16.0e6;

// Rasterises the plane in its PCA frame (principal axis along the pixel rows, so truck edges
// line up with the grid), closes it, traces every border, splits the borders into straight
// strings, fits them and lifts the segments back into the fitted plane (algorithm.md 6-8).
// Returns false when the plane is too small to rasterise.
bool extractPlaneLines(const PointList& points, const PointFeatures& features,
                       const Region& plane, PlaneLines& result);

}  // namespace wltcl::core
