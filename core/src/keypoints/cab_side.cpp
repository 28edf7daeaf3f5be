#include "wltcl/core/keypoints/cab_side.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace wltcl::core {
namespace {

// Points this far beyond a compartment end, within its width, belong to what stands there.
constexpr double kBeyondEndMargin = 0.3;
constexpr double kCell = 0.1;
constexpr double kCabReach = 3.0;
// A cab covers at least this share of the compartment's width (the narrowest cabs are about
// 1.5 m on 2.5 m bodies), or, seen from the side with its roof out of sight, this length
// (the shortest cabs are about 1.4 m).
constexpr double kCabWidthShare = 0.5;
constexpr double kCabSeenLength = 1.0;
constexpr std::size_t kMinimumCabCells = 20;
// A cab rises well above the compartment's floor (cabs are 2.0-3.3 m high, floors 0.9-1.5 m);
// a pallet, a kerb stone or a car bonnet beyond the rear does not. Only what stands this far
// above the floor counts as cab.
constexpr double kCabAboveFloor = 0.3;

}  // namespace

bool BeyondEnd::cabLike() const {
    return cells >= kMinimumCabCells && (widthShare >= kCabWidthShare || length >= kCabSeenLength);
}

BeyondEnd beyondEnd(const PointList& points, const Eigen::Vector3d& forward, const Eigen::Vector3d& left,
                    double end, double direction, double sideLow, double sideHigh, double floor) {
    std::set<std::tuple<long, long, long>> cells;
    std::set<long> sides, alongs;
    auto cellOf = [](double value) { return std::lround(std::floor(value / kCell)); };
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        if (p.z() < floor + kCabAboveFloor) continue;
        const double side = p.dot(left);
        if (side < sideLow - kBeyondEndMargin || side > sideHigh + kBeyondEndMargin) continue;
        const double past = direction * (p.dot(forward) - end);
        if (past < kBeyondEndMargin || past > kCabReach) continue;
        const long sideCell = cellOf(side), alongCell = cellOf(past);
        cells.emplace(alongCell, sideCell, cellOf(p.z()));
        sides.insert(sideCell);
        alongs.insert(alongCell);
    }
    BeyondEnd beyond;
    beyond.cells = cells.size();
    beyond.widthShare = std::min(1.0, static_cast<double>(sides.size()) * kCell / std::max(kCell, sideHigh - sideLow));
    beyond.length = static_cast<double>(alongs.size()) * kCell;
    return beyond;
}

int cabSideFromPoints(const PointList& points, const EdgeQuad& edges, const Eigen::Vector3d& forward) {
    const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(forward);
    double low = 1e300, high = -1e300, sideLow = 1e300, sideHigh = -1e300, floor = 1e300;
    for (const auto& line : edges)
        for (const auto& p : {line.start, line.end}) {
            floor = std::min(floor, p.z());
            low = std::min(low, p.dot(forward));
            high = std::max(high, p.dot(forward));
            sideLow = std::min(sideLow, p.dot(left));
            sideHigh = std::max(sideHigh, p.dot(left));
        }
    const BeyondEnd ahead = beyondEnd(points, forward, left, high, 1.0, sideLow, sideHigh, floor);
    const BeyondEnd behind = beyondEnd(points, forward, left, low, -1.0, sideLow, sideHigh, floor);
    if (ahead.cabLike() && !behind.cabLike()) return 1;
    if (behind.cabLike() && !ahead.cabLike()) return -1;
    if (!ahead.cabLike()) return 0;
    if (ahead.cells > 2 * behind.cells) return 1;
    if (behind.cells > 2 * ahead.cells) return -1;
    return 0;
}

}  // namespace wltcl::core
