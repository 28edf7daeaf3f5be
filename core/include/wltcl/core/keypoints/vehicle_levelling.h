#pragma once

#include <optional>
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
    Eigen::Vector2d heading = Eigen::Vector2d::UnitX();  // the longest level line's, in the world
};

// The vehicle's pitch from its long, nearly level lines (rails, floor edges, roof edges, all
// parallel to the vehicle's axis): their length-weighted median slope, about `pivot`.
VehicleLevelling levellingFrom(const std::vector<LineSegment>& segments, const Eigen::Vector3d& pivot);

// A body's top rails are straight and parallel to its floor: in the frame where the body stands
// level they lie level. The slope, in degrees, of the top of the rail running from `from` to
// `to` (two top corners of a fitted box), from the highest points along it; none when too
// little of the rail is seen to tell.
std::optional<double> railSlopeDegrees(const PointList& points, const Eigen::Vector3d& from, const Eigen::Vector3d& to);

// The slope along `heading`, in degrees, of both top rails of a fence box fitted in the frame
// of `points`, where both are seen and agree; none otherwise.
std::optional<double> railsSlopeDegrees(const PointList& points, const KeyPoints& keyPoints, const Eigen::Vector2d& heading);

// Below this the vehicle is taken as level: long lines scatter by about 0.1 deg, and the
// ends of a 14 m compartment move by less than 2.5 cm.
inline constexpr double kMinimumPitchDegrees = 0.3;

// Rails sloping by more than this in the frame a fence was fitted in show that the frame is not
// the body's.
inline constexpr double kRailsSlopeShowsPitch = 0.4;

// The levelling that tilts by `pitchDegrees` along `heading` about `pivot`.
VehicleLevelling levellingByPitch(const Eigen::Vector2d& heading, double pitchDegrees, const Eigen::Vector3d& pivot);

PointList transformed(const PointList& points, const Eigen::Isometry3d& transform);
std::vector<LineSegment> transformed(const std::vector<LineSegment>& segments, const Eigen::Isometry3d& transform);
std::vector<DetectedPlane> transformed(const std::vector<DetectedPlane>& planes, const Eigen::Isometry3d& transform);

// Turns the located geometry (key points, contour lines, axes, loadable box) from the level
// frame back into the world frame and records the pitch.
void returnToWorld(LocatorResult& result, const VehicleLevelling& levelling);

}  // namespace wltcl::core
