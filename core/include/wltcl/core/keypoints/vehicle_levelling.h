#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/geometry/line_segment.h"
#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// A bay that slopes under the level world frame the boards define (drainage toward the dock,
// a ramp) pitches the vehicle by a degree or two: over a 10 m compartment its ends then differ
// by 0.2-0.35 m in height, more than the fit's bands around a rail or a floor allow. The fit
// works in a frame where the vehicle stands level, and its result is turned back.
struct VehicleLevelling {
    Eigen::Isometry3d levelFromWorld = Eigen::Isometry3d::Identity();
    double pitchDegrees = 0.0;  // of the vehicle's long lines above the horizontal
    bool applied = false;       // false: the vehicle stands level within the lines' scatter
};

// The vehicle's pitch from its long, nearly level lines (rails, floor edges, roof edges, all
// parallel to the vehicle's axis): their length-weighted median slope, about `pivot`.
VehicleLevelling levellingFrom(const std::vector<LineSegment>& segments, const Eigen::Vector3d& pivot);

PointList transformed(const PointList& points, const Eigen::Isometry3d& transform);
std::vector<LineSegment> transformed(const std::vector<LineSegment>& segments, const Eigen::Isometry3d& transform);
std::vector<DetectedPlane> transformed(const std::vector<DetectedPlane>& planes, const Eigen::Isometry3d& transform);

// Turns the located geometry (key points, contour lines, axes, loadable box) from the level
// frame back into the world frame and records the pitch.
void returnToWorld(LocatorResult& result, const VehicleLevelling& levelling);

}  // namespace wltcl::core
