#pragma once

#include <Eigen/Core>

#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

// A rubber-band rectangle in normalised device coordinates (-1..1, y up), and optionally a depth
// range in the same units (-1 near, 1 far).
struct ScreenRectangle {
    double left = -1, right = 1, bottom = -1, top = 1;
    double nearDepth = -1, farDepth = 1;
};

// The selection frustum of a screen rectangle for a camera whose combined view-projection
// matrix maps world points to clip space: the planes where each clip coordinate meets the
// rectangle's edges (Gribb & Hartmann), so "inside" equals "projects into the rectangle, in front
// of the camera". Needs only the camera, not the graphics card: testable without OpenGL.
SelectionRegion frustumFromScreen(const Eigen::Matrix4d& viewProjection, const ScreenRectangle& rectangle);

// The frustum cut at `depth` metres from the eye along the viewing direction, so a board is
// picked without what lies behind it in the same rectangle.
SelectionRegion limitDepth(const SelectionRegion& frustum, const Eigen::Vector3d& eye, const Eigen::Vector3d& direction, double depth);

// Where a world point lands in normalised device coordinates (x, y, depth); w <= 0 is behind.
Eigen::Vector4d projectToScreen(const Eigen::Matrix4d& viewProjection, const Eigen::Vector3d& point);

}  // namespace wltcl::core
