#include "wltcl/core/keypoints/side_wall_body.h"

#include <algorithm>
#include <cmath>

namespace wltcl::core {
namespace {

// A box van's side wall: long, tall and vertical, its top well above any fence truck's cab.
constexpr double kMinimumWallLength = 2.5;
constexpr double kMinimumWallHeight = 1.2;
constexpr double kMinimumWallTop = 2.4;
constexpr double kVerticalSine = 0.1;
constexpr double kAxisCosine = 0.95;
constexpr std::size_t kMinimumWallPoints = 200;
// Points this close to a wall's plane belong to it.
constexpr double kWallThickness = 0.04;
// An end face stands within this of the wall's end.
constexpr double kEndFaceReach = 0.3;
constexpr double kMinimumBodyWidth = 1.4;
// Bands and cells for the wall's long edges.
constexpr double kHeightBand = 0.05;
constexpr double kCoverCell = 0.25;
constexpr double kEdgeCover = 0.5;
// The wall's top band, whose ends are the body's ends.
constexpr double kTopBand = 0.3;
// The top band covers less of the wall's run than the bottom: a cab continues the wall lower down.
constexpr double kTopCover = 0.4;
constexpr double kMaximumBodyWidth = 2.8;

double quantile(std::vector<double> values, double q) {
    const auto rank = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank), values.end());
    return values[rank];
}

double topOf(const DetectedPlane& plane) {
    const Eigen::Vector3d across = plane.normal.cross(plane.principalAxis);
    return plane.extentCentre.z() + 0.5 * (std::abs(plane.principalAxis.z()) * plane.length +
                                           std::abs(across.z()) * plane.width);
}

const DetectedPlane* highestSideWall(const std::vector<DetectedPlane>& planes, const Eigen::Vector3d& left) {
    const DetectedPlane* wall = nullptr;
    for (const auto& plane : planes) {
        if (std::abs(plane.normal.z()) > kVerticalSine || std::abs(plane.normal.dot(left)) < kAxisCosine) continue;
        if (plane.pointCount < kMinimumWallPoints || plane.length < kMinimumWallLength) continue;
        // The body's wall reaches higher than a cab's side wall beside or below it.
        if (!wall || topOf(plane) > topOf(*wall)) wall = &plane;
    }
    return wall;
}

// Which (height band, along cell) of a wall hold points, between two along positions.
class CoverGrid {
public:
    CoverGrid(const std::vector<double>& alongs, const std::vector<double>& heights, double first, double last)
        : first_(first), lowest_(*std::min_element(heights.begin(), heights.end())) {
        cells_ = std::max(1, static_cast<int>(std::ceil((last - first) / kCoverCell)));
        const double highest = *std::max_element(heights.begin(), heights.end());
        bands_ = std::max(1, static_cast<int>(std::ceil((highest - lowest_) / kHeightBand)) + 1);
        seen_.assign(static_cast<std::size_t>(bands_ * cells_), 0);
        for (std::size_t i = 0; i < alongs.size(); ++i) {
            if (alongs[i] < first || alongs[i] > last) continue;
            const int band = std::min(bands_ - 1, static_cast<int>((heights[i] - lowest_) / kHeightBand));
            const int cell = std::min(cells_ - 1, static_cast<int>((alongs[i] - first) / kCoverCell));
            seen_[static_cast<std::size_t>(band * cells_ + cell)] = 1;
        }
    }
    int highestCovered(double share) const {
        for (int band = bands_ - 1; band >= 0; --band)
            if (cover(band) >= share) return band;
        return -1;
    }
    int lowestCovered(double share) const {
        for (int band = 0; band < bands_; ++band)
            if (cover(band) >= share) return band;
        return -1;
    }
    double bandBottom(int band) const { return lowest_ + band * kHeightBand; }
    double bandTop(int band) const { return lowest_ + (band + 1) * kHeightBand; }

private:
    double cover(int band) const {
        int n = 0;
        for (int c = 0; c < cells_; ++c) n += seen_[static_cast<std::size_t>(band * cells_ + c)];
        return static_cast<double>(n) / cells_;
    }
    double first_, lowest_;
    int cells_ = 1, bands_ = 1;
    std::vector<unsigned char> seen_;
};

// The wall's rectangle from every point on its plane (plane regions stop short of the edges).
// The top is the wall's highest band; the ends are where that band ends, because a cabover cab's
// side wall often continues the body's below the cab roof; the bottom is the lowest band still
// covered along most of that length (wheels, steps and guards in its plane are short).
bool measureWall(const PointList& points, const Eigen::Vector3d& forward, const Eigen::Vector3d& left,
                 double side, SideWallBody& body) {
    std::vector<double> alongs, heights;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (std::abs(p.dot(left) - side) > kWallThickness) continue;
        alongs.push_back(p.dot(forward));
        heights.push_back(p.z());
    }
    if (alongs.size() < kMinimumWallPoints) return false;
    body.nearSide = side;
    const CoverGrid all(alongs, heights, quantile(alongs, 0.002), quantile(alongs, 0.998));
    const int highBand = all.highestCovered(kTopCover);
    if (highBand < 0) return false;
    body.top = all.bandTop(highBand);
    std::vector<double> topAlongs;
    for (std::size_t i = 0; i < alongs.size(); ++i)
        if (heights[i] > body.top - kTopBand && heights[i] <= body.top) topAlongs.push_back(alongs[i]);
    if (topAlongs.size() < kMinimumWallPoints / 10) return false;
    body.rear = quantile(topAlongs, 0.002);
    body.front = quantile(topAlongs, 0.998);
    const CoverGrid body_(alongs, heights, body.rear, body.front);
    const int lowBand = body_.lowestCovered(kEdgeCover);
    if (lowBand < 0) return false;
    body.bottom = body_.bandBottom(lowBand);
    return true;
}

// The far side from an end face's extent across: the face above the cab or the rear doors.
bool widthFromEndFace(const std::vector<DetectedPlane>& planes, const PointList& points,
                      const Eigen::Vector3d& forward, const Eigen::Vector3d& left, SideWallBody& body) {
    // The body lies on the side of the wall where the cloud is.
    double sideSum = 0.0;
    for (const auto& point : points) sideSum += point.cast<double>().dot(left);
    const double towardFar = sideSum / static_cast<double>(points.size()) > body.nearSide ? 1.0 : -1.0;
    double bestFar = body.nearSide;
    for (const auto& plane : planes) {
        if (std::abs(plane.normal.z()) > kVerticalSine || std::abs(plane.normal.dot(forward)) < kAxisCosine) continue;
        const double at = plane.centroid.dot(forward);
        const bool atFront = std::abs(at - body.front) < kEndFaceReach;
        const bool atRear = std::abs(at - body.rear) < kEndFaceReach;
        if (!atFront && !atRear) continue;
        std::vector<double> sides;
        for (const auto& point : points) {
            const Eigen::Vector3d p = point.cast<double>();
            if (std::abs(p.dot(forward) - at) > kWallThickness || p.z() < body.bottom || p.z() > body.top) continue;
            sides.push_back(p.dot(left));
        }
        if (sides.size() < kMinimumWallPoints / 4) continue;
        const double far = quantile(sides, towardFar > 0 ? 0.998 : 0.002);
        const double width = std::abs(far - body.nearSide);
        if (width < kMinimumBodyWidth || width > kMaximumBodyWidth) continue;
        if (std::abs(far - body.nearSide) > std::abs(bestFar - body.nearSide)) {
            bestFar = far;
            body.widthEvidence = atFront ? "the front face's width" : "the rear face's width";
        }
    }
    body.farSide = bestFar;
    return bestFar != body.nearSide;
}

}  // namespace

std::optional<SideWallBody> fitSideWallBody(const std::vector<DetectedPlane>& planes,
                                            const PointList& points, const Eigen::Vector3d& forward,
                                            const Eigen::Vector3d& left, std::string& failure) {
    const DetectedPlane* wall = highestSideWall(planes, left);
    if (!wall) {
        failure = "no pair of top edges and no long side wall";
        return std::nullopt;
    }
    SideWallBody body;
    if (!measureWall(points, forward, left, wall->centroid.dot(left), body)) {
        failure = "no pair of top edges and too few points on the side wall";
        return std::nullopt;
    }
    if (body.top - body.bottom < kMinimumWallHeight || body.top < kMinimumWallTop) {
        failure = "no pair of top edges, and the side wall is too low for a closed body";
        return std::nullopt;
    }
    if (!widthFromEndFace(planes, points, forward, left, body)) {
        failure = "closed body seen from one side only: no end face shows its width";
        return std::nullopt;
    }
    return body;
}

}  // namespace wltcl::core
