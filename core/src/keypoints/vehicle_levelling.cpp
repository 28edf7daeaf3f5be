#include "wltcl/core/keypoints/vehicle_levelling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace wltcl::core {
namespace {

// Lines shorter than this carry too much of the raster's direction error to measure a pitch.
constexpr double kMinimumLineLength = 1.0;
// The vehicle's long lines run within this of the longest level line's heading...
const double kHeadingCosine = std::cos(3.0 * M_PI / 180.0);
// ...and slope by less than this (a slope of 1-2 deg is what bays have; a line steeper than
// 5 deg is not along the vehicle).
const double kMaximumSlope = std::tan(5.0 * M_PI / 180.0);
// The longest line must be at least this long for its heading to be the vehicle's.
constexpr double kMinimumReferenceLength = 2.0;
// Bays slope by 1-2 deg; a median beyond this is lines that are not along the vehicle (a cab's
// roof edge, cargo), and levelling by it would tilt a level truck.
constexpr double kMaximumPitchDegrees = 3.0;

double horizontalLength(const Eigen::Vector3d& d) { return std::hypot(d.x(), d.y()); }

// The rail's top is the highest point in each stretch within its side band (rays at grazing
// incidence also hit its inner face, lower down, and more of it nearer the scanner), and only
// a little above or below the fitted corner's height (cargo standing taller stays out).
constexpr double kRailSideBand = 0.06;
constexpr double kRailHeightBand = 0.25;
constexpr double kRailStretch = 0.5;
constexpr double kRailBeyondCorner = 0.5;
// The stretches with a top must span this share of the rail, at least kMinimumRailStretches.
constexpr double kRailSeenShare = 0.6;
constexpr std::size_t kMinimumRailStretches = 4;
// The rails' tops, read this way on 400 development fence trucks in the world frame, sloped
// within 0.15 deg of the truth for 9 in 10 (a cab's or cargo's top in the band put a few
// beyond 1 deg): the two rails count only when they agree within this.
constexpr double kRailSlopesAgree = 0.3;

// Theil-Sen: the median of the pairwise slopes, which a few stretches topped by something
// else do not move.
double medianPairwiseSlope(const std::vector<Eigen::Vector2d>& samples) {
    std::vector<double> slopes;
    for (std::size_t i = 0; i < samples.size(); ++i)
        for (std::size_t j = i + 1; j < samples.size(); ++j)
            slopes.push_back((samples[j].y() - samples[i].y()) / (samples[j].x() - samples[i].x()));
    // The median; with an even count, the mean of the two middle slopes.
    const auto middle = slopes.begin() + static_cast<std::ptrdiff_t>(slopes.size() / 2);
    std::nth_element(slopes.begin(), middle, slopes.end());
    if (slopes.size() % 2 == 1) return *middle;
    return 0.5 * (*middle + *std::max_element(slopes.begin(), middle));
}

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
    levelling.heading = heading;
    levelling.pitchDegrees = std::atan(median) * 180.0 / M_PI;
    if (std::abs(levelling.pitchDegrees) < kMinimumPitchDegrees ||
        std::abs(levelling.pitchDegrees) > kMaximumPitchDegrees)
        return levelling;
    return levellingByPitch(heading, levelling.pitchDegrees, pivot);
}

std::optional<double> railSlopeDegrees(const PointList& points, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    Eigen::Vector3d along = to - from;
    along.z() = 0.0;
    const double length = along.norm();
    // No vehicle's rail is longer than this; a degenerate box is not read at all.
    constexpr double kLongestRail = 30.0;
    if (!std::isfinite(length) || length < 1e-6 || length > kLongestRail) return std::nullopt;
    along /= length;
    const Eigen::Vector3d across(-along.y(), along.x(), 0.0);
    const double height = 0.5 * (from.z() + to.z());
    const auto stretches = static_cast<std::size_t>(std::ceil((length + 2.0 * kRailBeyondCorner) / kRailStretch));
    std::vector<double> top(stretches, -std::numeric_limits<double>::infinity());
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>() - from;
        const double s = p.dot(along) + kRailBeyondCorner;
        if (s < 0.0 || std::abs(p.dot(across)) >= kRailSideBand || std::abs(point.z() - height) >= kRailHeightBand) continue;
        const auto index = static_cast<std::size_t>(s / kRailStretch);
        if (index < stretches) top[index] = std::max(top[index], static_cast<double>(point.z()));
    }
    std::vector<Eigen::Vector2d> samples;
    for (std::size_t i = 0; i < stretches; ++i)
        if (std::isfinite(top[i])) samples.emplace_back((static_cast<double>(i) + 0.5) * kRailStretch, top[i]);
    if (samples.size() < kMinimumRailStretches || samples.back().x() - samples.front().x() < kRailSeenShare * length)
        return std::nullopt;
    return std::atan(medianPairwiseSlope(samples)) * 180.0 / M_PI;
}

std::optional<double> railsSlopeDegrees(const PointList& points, const KeyPoints& keyPoints, const Eigen::Vector2d& heading) {
    // Top corners: 4 front-left, 5 front-right, 6 rear-right, 7 rear-left.
    const auto left = railSlopeDegrees(points, keyPoints[7], keyPoints[4]);
    const auto right = railSlopeDegrees(points, keyPoints[6], keyPoints[5]);
    if (!left || !right || std::abs(*left - *right) > kRailSlopesAgree) return std::nullopt;
    const Eigen::Vector3d rearToFront = keyPoints[4] - keyPoints[7];
    const double sense = heading.dot(rearToFront.head<2>()) >= 0.0 ? 1.0 : -1.0;
    return sense * 0.5 * (*left + *right);
}

VehicleLevelling levellingByPitch(const Eigen::Vector2d& heading, double pitchDegrees, const Eigen::Vector3d& pivot) {
    VehicleLevelling levelling;
    levelling.heading = heading;
    levelling.pitchDegrees = pitchDegrees;
    // Rotating about the horizontal axis across the heading by -pitch lays the lines level.
    const Eigen::Vector3d forward(heading.x(), heading.y(), 0.0);
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(forward);
    const Eigen::AngleAxisd rotation(pitchDegrees * M_PI / 180.0, across);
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
