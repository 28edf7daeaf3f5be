#include "wltcl/core/keypoints/vehicle_levelling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wltcl::core {
namespace {

// Lines shorter than this carry too much of the raster's direction error to measure a pitch.
constexpr double kMinimumLineLength = 1.0;
// The vehicle's long lines run within this of the longest level line's heading...
const double kHeadingCosine = std::cos(3.0 * M_PI / 180.0);
// ...and slope by less than this (a slope of 1-2 deg is what bays have; a line steeper than
// 5 deg is not along the vehicle).
const double kMaximumSlope = std::tan(5.0 * M_PI / 180.0);
// Below this the vehicle is taken as level: long lines scatter by about 0.1 deg, and the
// ends of a 14 m compartment move by less than 2.5 cm.
constexpr double kMinimumPitchDegrees = 0.3;
// The longest line must be at least this long for its heading to be the vehicle's.
constexpr double kMinimumReferenceLength = 2.0;
// Bays slope by 1-2 deg; a median beyond this is lines that are not along the vehicle (a cab's
// roof edge, cargo), and levelling by it would tilt a level truck.
constexpr double kMaximumPitchDegrees = 3.0;

double horizontalLength(const Eigen::Vector3d& d) { return std::hypot(d.x(), d.y()); }

}  // namespace

VehicleLevelling levellingFrom(const std::vector<LineSegment>& segments, const Eigen::Vector3d& pivot) {
    VehicleLevelling levelling;
    const LineSegment* longest = nullptr;
    for (const auto& line : segments) {
        const Eigen::Vector3d d = line.end - line.start;
        if (std::abs(d.z()) > kMaximumSlope * horizontalLength(d)) continue;
        if (!longest || line.length() > longest->length()) longest = &line;
    }
    if (!longest || longest->length() < kMinimumReferenceLength) return levelling;
    const Eigen::Vector3d reference = longest->end - longest->start;
    const Eigen::Vector2d heading = reference.head<2>().normalized();
    std::vector<std::pair<double, double>> slopes;  // (slope along heading, length)
    double total = 0.0;
    for (const auto& line : segments) {
        const Eigen::Vector3d d = line.end - line.start;
        const double horizontal = horizontalLength(d);
        if (line.length() < kMinimumLineLength || horizontal <= 0.0) continue;
        const double along = heading.dot(d.head<2>());
        if (std::abs(along) < kHeadingCosine * horizontal) continue;
        const double slope = d.z() / along;  // rise per metre along the heading
        if (std::abs(slope) > kMaximumSlope) continue;
        slopes.emplace_back(slope, line.length());
        total += line.length();
    }
    if (slopes.empty()) return levelling;
    std::sort(slopes.begin(), slopes.end());
    double running = 0.0, median = slopes.back().first;
    for (const auto& [slope, length] : slopes) {
        running += length;
        if (running >= 0.5 * total) {
            median = slope;
            break;
        }
    }
    levelling.pitchDegrees = std::atan(median) * 180.0 / M_PI;
    if (std::abs(levelling.pitchDegrees) < kMinimumPitchDegrees ||
        std::abs(levelling.pitchDegrees) > kMaximumPitchDegrees)
        return levelling;
    // Rotating about the horizontal axis across the heading by -pitch lays the lines level.
    const Eigen::Vector3d forward(heading.x(), heading.y(), 0.0);
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(forward);
    const Eigen::AngleAxisd rotation(std::atan(median), across);
    levelling.levelFromWorld = Eigen::Translation3d(pivot) * rotation * Eigen::Translation3d(-pivot);
    levelling.applied = true;
    return levelling;
}

PointList transformed(const PointList& points, const Eigen::Isometry3d& transform) {
    const Eigen::Isometry3f t = transform.cast<float>();
    PointList out;
    out.reserve(points.size());
    for (const auto& p : points) out.push_back(t * p);
    return out;
}

std::vector<LineSegment> transformed(const std::vector<LineSegment>& segments, const Eigen::Isometry3d& transform) {
    std::vector<LineSegment> out = segments;
    for (auto& line : out) {
        line.start = transform * line.start;
        line.end = transform * line.end;
    }
    return out;
}

std::vector<DetectedPlane> transformed(const std::vector<DetectedPlane>& planes, const Eigen::Isometry3d& transform) {
    std::vector<DetectedPlane> out = planes;
    for (auto& plane : out) {
        plane.centroid = transform * plane.centroid;
        plane.extentCentre = transform * plane.extentCentre;
        plane.normal = transform.linear() * plane.normal;
        plane.principalAxis = transform.linear() * plane.principalAxis;
    }
    return out;
}

void returnToWorld(LocatorResult& result, const VehicleLevelling& levelling) {
    if (!levelling.applied) return;
    const Eigen::Isometry3d worldFromLevel = levelling.levelFromWorld.inverse();
    for (auto& p : result.keyPoints) p = worldFromLevel * p;
    for (auto& line : result.contourLines) {
        line.start = worldFromLevel * line.start;
        line.end = worldFromLevel * line.end;
    }
    auto& axes = result.vehicleAxes;
    axes.forward = worldFromLevel.linear() * axes.forward;
    axes.left = worldFromLevel.linear() * axes.left;
    axes.up = worldFromLevel.linear() * axes.up;
    result.loadableRegion.centre = worldFromLevel * result.loadableRegion.centre;
    result.loadableRegion.pitchDegrees = std::asin(std::clamp(axes.forward.z(), -1.0, 1.0)) * 180.0 / M_PI;
    char text[120];
    std::snprintf(text, sizeof text, "the vehicle stands on a slope: fitted level, pitched %+.1f deg", levelling.pitchDegrees);
    result.evidence.insert(result.evidence.begin(), text);
}

}  // namespace wltcl::core
