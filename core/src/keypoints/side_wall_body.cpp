#include "wltcl/core/common/quantile.h"
#include "wltcl/core/keypoints/cab_side.h"
#include "wltcl/core/keypoints/side_wall_body.h"

#include <algorithm>
#include <cmath>
#include <tuple>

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
// An end face's points lie within this of the wall's end, at least this many of them.
constexpr double kEndFaceDepth = 0.15;
constexpr std::size_t kMinimumEndFacePoints = 20;
// The far side's face, if in sight, lies within this of the width found.
constexpr double kFarFaceMargin = 0.15;
constexpr double kMinimumBodyWidth = 1.4;
// Seen at a grazing angle an end face's points are sparse across, but not this sparse.
constexpr double kEndFaceGap = 0.3;
// Points of one scan line across an end face lie within this of each other; from one line to the
// next the gap grows by at most this factor.
constexpr double kSameColumn = 0.03;
constexpr double kColumnGapGrowth = 1.8;
// Bands and cells for the wall's long edges.
constexpr double kHeightBand = 0.05;
constexpr double kCoverCell = 0.25;
constexpr double kEdgeCover = 0.5;
// The wall's top band, whose ends are the body's ends.
constexpr double kTopBand = 0.3;
// The top band covers less of the wall's run than the bottom: a cab continues the wall lower down.
constexpr double kTopCover = 0.4;
constexpr double kMaximumBodyWidth = 2.8;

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
    std::vector<double> order = alongs;  // quantile reorders; alongs stays paired with heights
    const CoverGrid all(alongs, heights, quantile(order, 0.002), quantile(order, 0.998));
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

// How far an end face runs across from the wall without a break: an end face meets the wall at
// the body's corner and spans the body; points of something else that happen to lie at the
// wall's end (a flatbed's load beside a neighbour's van) leave a gap at the wall. Seen at a
// grazing angle the face's points come in columns, one per scan line, whose gaps grow steadily
// across the face as the angle grows; a break is a gap well beyond that growth.
double continuousWidth(std::vector<double>& away) {
    if (away.size() < kMinimumEndFacePoints) return 0.0;
    std::sort(away.begin(), away.end());
    double reach = 0.0, columnGap = 0.0;
    std::size_t inRun = 0;
    for (double a : away) {
        const double gap = a - reach;
        if (gap > std::max(kEndFaceGap, kColumnGapGrowth * columnGap)) break;
        if (gap > kSameColumn) columnGap = gap;
        reach = a;
        ++inRun;
    }
    if (inRun < kMinimumEndFacePoints) return 0.0;
    away.resize(inRun);
    return quantile(away, 0.98);
}

// The far side from an end face's extent across: the face above the cab or the rear doors,
// from its points directly (seen at a grazing angle from beside the body it forms no plane).
// The body lies on the side of the wall where an end face joins it; the wall alone does not
// tell which way it faces.
bool widthFromEndFace(const PointList& points, const Eigen::Vector3d& forward, const Eigen::Vector3d& left,
                      SideWallBody& body) {
    double sideSum = 0.0;
    for (const auto& point : points) sideSum += point.cast<double>().dot(left);
    const double towardCloud = sideSum / static_cast<double>(points.size()) > body.nearSide ? 1.0 : -1.0;
    double best = 0.0;
    for (const double towardFar : {towardCloud, -towardCloud}) {
        std::vector<double> front, rear;
        for (const auto& point : points) {
            const Eigen::Vector3d p = point.cast<double>();
            if (p.z() < body.bottom || p.z() > body.top) continue;
            const double along = p.dot(forward), away = (p.dot(left) - body.nearSide) * towardFar;
            if (away < kWallThickness) continue;
            if (std::abs(along - body.front) < kEndFaceDepth) front.push_back(away);
            if (std::abs(along - body.rear) < kEndFaceDepth) rear.push_back(away);
        }
        for (auto* face : {&front, &rear}) {
            const double width = continuousWidth(*face);
            if (width < kMinimumBodyWidth || width > kMaximumBodyWidth || width <= best) continue;
            best = width;
            body.farSide = body.nearSide + towardFar * width;
            body.widthEvidence = face == &front ? "the front face's width" : "the rear face's width";
        }
        // The side where the cloud lies wins when both sides show a face.
        if (best > 0.0) break;
    }
    return best > 0.0;
}

// Typical box bodies, by length (inner width): a 3.5 t van's below 6 m, a 7.5 t truck's up to
// 9 m, a heavy truck's beyond (2.55 m outside is the legal limit). Bodies lie within about 0.2 m
// of these, which moves the far corners by that much and no more.
double typicalBodyWidth(double length) { return length < 6.0 ? 2.0 : length < 9.0 ? 2.3 : 2.45; }

// A van's cab stands right behind the body (within a cab's gap of the wall's end: a wall seen
// ending short of it went out of sight), in line with its side (a cab is at most a little
// narrower than the body: a vehicle parked beside stands a gap away), and lower than the box
// (a cab taller than the wall is a fence truck's, its fences taken for a wall).
constexpr double kCabGapAtMost = 0.6;
constexpr double kCabInsetAtMost = 0.3;
constexpr double kCabBelowTheTop = 0.1;

bool cabFitsTheBody(const PointList& points, const Eigen::Vector3d& forward, const Eigen::Vector3d& left,
                    const SideWallBody& body, double end, double outward, double towardBody, double width) {
    constexpr double kCabLengthAtMost = 3.0, kAboveFloor = 0.3;
    std::vector<double> pasts, insets, heights;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double past = outward * (p.dot(forward) - end);
        const double in = towardBody * (p.dot(left) - body.nearSide);
        if (past <= 0.0 || past > kCabLengthAtMost || in < -kWallThickness || in > width) continue;
        if (p.z() < body.bottom + kAboveFloor) continue;
        pasts.push_back(past);
        insets.push_back(in);
        heights.push_back(p.z());
    }
    if (pasts.empty()) return false;
    return quantile(pasts, 0.02) <= kCabGapAtMost && quantile(insets, 0.05) <= kCabInsetAtMost &&
           quantile(heights, 0.98) <= body.top - kCabBelowTheTop;
}

// Without an end face in sight (the scanner beside the body, between its ends, the roof above
// it) the width is the typical one, on the side of the wall where the cab stands: beyond one of
// the wall's ends a cab covers most of a body's width on that side, and on the other only what
// stands beside the truck (a person, a post) and the cab's own side wall. Where the ends or the
// sides do not tell one from the other, which side the body lies on is not known.
constexpr double kCabSideShare = 0.5;
constexpr double kOtherSideShare = 0.35;

bool widthFromTheCab(const PointList& points, const Eigen::Vector3d& forward, const Eigen::Vector3d& left,
                     SideWallBody& body) {
    const double width = typicalBodyWidth(body.front - body.rear);
    int cabEnds = 0;
    double towardBody = 0.0;
    for (const double outward : {1.0, -1.0}) {
        const double end = outward > 0 ? body.front : body.rear;
        const BeyondEnd plus = beyondEnd(points, forward, left, end, outward, body.nearSide, body.nearSide + width, body.bottom);
        const BeyondEnd minus = beyondEnd(points, forward, left, end, outward, body.nearSide - width, body.nearSide, body.bottom);
        for (const auto& [cab, other, toward] : {std::tuple{plus, minus, 1.0}, std::tuple{minus, plus, -1.0}}) {
            if (!cab.cabLike() || cab.widthShare < kCabSideShare || other.widthShare >= kOtherSideShare) continue;
            if (!cabFitsTheBody(points, forward, left, body, end, outward, toward, width)) continue;
            ++cabEnds;
            towardBody = toward;
        }
    }
    if (cabEnds != 1) return false;
    body.farSide = body.nearSide + towardBody * width;
    body.widthFromPrior = true;
    body.widthEvidence = "a typical box body's width for its length (no end face in sight), on the cab's side";
    return true;
}

// A closed van hides its far side from a scanner beside it; an open body with tall sides shows
// the far side's inner face over most of its length.
bool farSideSeen(const PointList& points, const Eigen::Vector3d& forward, const Eigen::Vector3d& left,
                 const SideWallBody& body) {
    std::size_t seen = 0;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double along = p.dot(forward);
        if (along < body.rear + kEndFaceDepth * 2 || along > body.front - kEndFaceDepth * 2) continue;
        if (p.z() < body.bottom + kFarFaceMargin || p.z() > body.top - kFarFaceMargin) continue;
        if (std::abs(p.dot(left) - body.farSide) < kFarFaceMargin) ++seen;
    }
    return seen >= kMinimumWallPoints / 2;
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
    if (!widthFromEndFace(points, forward, left, body) && !widthFromTheCab(points, forward, left, body)) {
        failure = "closed body seen from one side only: no end face shows its width, and no cab beside one end "
                  "tells on which side of the wall the body lies";
        return std::nullopt;
    }
    if (farSideSeen(points, forward, left, body)) {
        failure = "no pair of top edges, and the far side's inner face is in sight: an open body with "
                  "tall sides, not a closed van";
        return std::nullopt;
    }
    return body;
}

}  // namespace wltcl::core
