#include "wltcl/core/keypoints/end_profile.h"

#include "wltcl/core/common/quantile.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wltcl::core {
namespace {

// Bins along the box; a closing face is a few centimetres thick, a scan line spacing at the
// far end of the bay is up to about 10 cm, so a closed stretch is looked for over 3 bins.
constexpr double kAlongBin = 0.05;
constexpr int kWindowBins = 3;
constexpr double kSideCell = 0.1;
// The rails and the fences' inner faces are left out: only the width between them counts.
constexpr double kRailInset = 0.15;
constexpr double kBelowTop = kClosingSurfaceBelowRails;
// Below the rails by this much is inside the compartment (floor, cargo, inner faces).
constexpr double kBelowRails = 0.15;
// This share of the width covered closes the compartment (cargo stands on part of the width).
constexpr double kClosedShare = 0.7;
// A roof covers the width nearly completely; cargo standing above the rails leaves gaps.
constexpr double kRoofShare = 0.9;
// Beyond the rails' ends by this much the search goes on (a cab starts within a gap).
constexpr double kBeyondRails = 0.5;
// Below this share of the width covered the top is open again (cargo standing apart).
constexpr double kOpenShare = 0.35;
// Both rails reach at most this far past a real end (a headboard's or gate's thickness, the
// scatter of the rails' last points); cargo has the compartment, and both rails, beyond it.
constexpr double kBothRailsPastEnd = 0.2;
// Past a headboard the top opens again for at most a cab's gap (0.3 m); cargo stands at least
// this far from the end face that closes the compartment behind it, and that face stands where
// the longer rail ends, within this.
constexpr double kOpenBeforeSecondFace = 0.5;
constexpr double kSecondFaceAtRailEnd = 0.3;
// The open stretch is the compartment going on when something of it shows below the rails
// (floor, cargo, the far fence's inner face) along this share of it, or when it is longer than
// a cab's roof can go unseen: a rail runs along a cab only at the cab roof's height, and that
// roof closes windows every few scan lines.
constexpr double kCompartmentBelowShare = 0.25;
constexpr double kLongOpenStretch = 2.0;
// The shortest cab roof.
constexpr double kCabRoofLength = 1.2;

struct Grid {
    double alongStart = 0, sideStart = 0;
    int alongBins = 0, sideCells = 0;
    std::vector<unsigned char> high;  // alongBins x sideCells
    std::vector<unsigned char> low;   // alongBins: any point inside below the rails
};

Grid highGrid(const PointList& points, const CompartmentSpan& span, double beyond) {
    Grid grid;
    grid.alongStart = span.rear - beyond;
    grid.sideStart = span.right + kRailInset;
    grid.alongBins = std::max(1, static_cast<int>(std::ceil((span.front - span.rear + 2 * beyond) / kAlongBin)));
    grid.sideCells = std::max(1, static_cast<int>(std::floor((span.left_ - span.right - 2 * kRailInset) / kSideCell)));
    grid.high.assign(static_cast<std::size_t>(grid.alongBins * grid.sideCells), 0);
    grid.low.assign(static_cast<std::size_t>(grid.alongBins), 0);
    const double sideCell = (span.left_ - span.right - 2 * kRailInset) / grid.sideCells;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const int a = static_cast<int>(std::floor((p.dot(span.forward) - grid.alongStart) / kAlongBin));
        const int s = static_cast<int>(std::floor((p.dot(span.left) - grid.sideStart) / sideCell));
        if (a < 0 || a >= grid.alongBins || s < 0 || s >= grid.sideCells) continue;
        if (p.z() >= span.top - kBelowTop) grid.high[static_cast<std::size_t>(a * grid.sideCells + s)] = 1;
        else if (p.z() < span.top - kBelowRails) grid.low[static_cast<std::size_t>(a)] = 1;
    }
    return grid;
}

// Share of side cells with a high point in bins [a, a + kWindowBins).
double windowCover(const Grid& grid, int a) {
    int covered = 0;
    for (int s = 0; s < grid.sideCells; ++s) {
        bool any = false;
        for (int k = a; k < std::min(grid.alongBins, a + kWindowBins) && !any; ++k)
            any = grid.high[static_cast<std::size_t>(k * grid.sideCells + s)] != 0;
        covered += any;
    }
    return static_cast<double>(covered) / grid.sideCells;
}

// The grid over the stretch between `from` and `to` (along, either order), when the span is
// wide enough to have cells between its rails.
std::optional<Grid> stretchGrid(const PointList& points, const CompartmentSpan& span, double from, double to) {
    if (span.left_ - span.right < 2 * kRailInset + kSideCell) return std::nullopt;
    CompartmentSpan stretch = span;
    stretch.rear = std::min(from, to);
    stretch.front = std::max(from, to);
    return highGrid(points, stretch, 0.0);
}

}  // namespace

ClosedEnds findClosedEnds(const PointList& points, const CompartmentSpan& span) {
    ClosedEnds ends;
    if (span.left_ - span.right < 2 * kRailInset + kSideCell || span.front <= span.rear) return ends;
    const Grid grid = highGrid(points, span, kBeyondRails);
    const int middle = static_cast<int>((0.5 * (span.front + span.rear) - grid.alongStart) / kAlongBin);
    ends.middleOpen = windowCover(grid, std::max(0, middle - 1)) < kClosedShare;
    if (!ends.middleOpen) return ends;
    // The closing face's inner edge: the first bin of the closed window with any high point.
    auto anyHigh = [&](int a) {
        for (int s = 0; s < grid.sideCells; ++s)
            if (grid.high[static_cast<std::size_t>(a * grid.sideCells + s)]) return true;
        return false;
    };
    // A closing stretch with both rails running on well past it is cargo standing in a
    // compartment that goes on; the first stretch nearer the rails' common end closes it.
    const double frontLimit = span.bothRailsFront - kBothRailsPastEnd;
    const double rearLimit = span.bothRailsRear + kBothRailsPastEnd;
    auto along = [&](int a) { return grid.alongStart + a * kAlongBin; };
    auto bin = [&](double at) { return static_cast<int>(std::floor((at - grid.alongStart) / kAlongBin)); };
    // No open window between bins `from` and `to` (inclusive, either order).
    auto closedBetween = [&](int from, int to) {
        for (int a = std::min(from, to); a <= std::max(from, to) - kWindowBins + 1; ++a)
            if (windowCover(grid, a) < kOpenShare) return false;
        return true;
    };
    const int frontRails = std::min(grid.alongBins - 1, bin(span.front));
    const int rearRails = std::max(0, bin(span.rear));
    // From the closed window at `a`, outward (+1 or -1): the top opens for kOpenBeforeSecondFace
    // or more and closes again within kSecondFaceAtRailEnd of where the longer rail ends.
    auto closesAgainAtTheRailsEnd = [&](int a, int outward, double railEnd) {
        if (std::abs(railEnd) > 1e299) return false;
        const int end = bin(railEnd);
        int b = a;
        while (b >= 0 && b + kWindowBins <= grid.alongBins && windowCover(grid, b) >= kOpenShare) b += outward;
        const int openFrom = b;
        while (b >= 0 && b + kWindowBins <= grid.alongBins && windowCover(grid, b) < kClosedShare) b += outward;
        if (b < 0 || b + kWindowBins > grid.alongBins) return false;
        const double open = std::abs(b - openFrom) * kAlongBin;
        if (open < kOpenBeforeSecondFace || std::abs(b - end) * kAlongBin > kSecondFaceAtRailEnd) return false;
        int lowBins = 0;
        for (int k = std::min(openFrom, b); k < std::max(openFrom, b); ++k) lowBins += grid.low[static_cast<std::size_t>(k)] != 0;
        return open >= kLongOpenStretch || lowBins >= kCompartmentBelowShare * std::abs(b - openFrom);
    };
    // Past a closing stretch taken for cargo, the next closing face lies where the top has opened
    // again. Within a stretch that stays closed for a cab's length up to the rails' end, a window
    // near the rails' end is not a face of its own (else a cab roof as high as the fences ends
    // the compartment where its last scan lines are); in a shorter one it is the end face, with
    // the rails' last points scattered past it. `a` is the window's first bin walking out to the
    // front, its last walking out to the rear.
    auto skipClosed = [&](int& a, int outward) {
        auto nextStart = [&] { return outward > 0 ? a + 1 : a - kWindowBins; };
        while (nextStart() >= 0 && nextStart() + kWindowBins <= grid.alongBins &&
               windowCover(grid, nextStart()) >= kOpenShare)
            a += outward;
    };
    for (int a = middle; a + kWindowBins <= grid.alongBins; ++a) {
        if (windowCover(grid, a) < kClosedShare) continue;
        int first = a;
        while (!anyHigh(first)) ++first;
        if (along(first) >= frontLimit && closesAgainAtTheRailsEnd(a, 1, span.eitherRailFront)) {
            skipClosed(a, 1);
            continue;
        }
        if (along(first) < frontLimit) {
            const bool toTheRailsEnd = closedBetween(first, frontRails);
            if (!ends.frontUnresolved && toTheRailsEnd) ends.frontUnresolved = along(first);
            if (toTheRailsEnd && span.front - along(first) >= kCabRoofLength) skipClosed(a, 1);
            continue;
        }
        ends.front = along(first);
        int inner = a;
        while (inner - 1 > middle && windowCover(grid, inner - 1) >= kOpenShare) --inner;
        ends.frontGradual = (a - inner) * kAlongBin;
        break;
    }
    for (int a = middle; a - kWindowBins + 1 >= 0; --a) {
        if (windowCover(grid, a - kWindowBins + 1) < kClosedShare) continue;
        int last = a;
        while (!anyHigh(last)) --last;
        if (along(last + 1) <= rearLimit && closesAgainAtTheRailsEnd(a - kWindowBins + 1, -1, span.eitherRailRear)) {
            skipClosed(a, -1);
            continue;
        }
        if (along(last + 1) > rearLimit) {
            const bool toTheRailsEnd = closedBetween(rearRails, last);
            if (!ends.rearUnresolved && toTheRailsEnd) ends.rearUnresolved = along(last + 1);
            if (toTheRailsEnd && along(last + 1) - span.rear >= kCabRoofLength) skipClosed(a, -1);
            continue;
        }
        ends.rear = along(last + 1);
        int inner = a;
        while (inner + 1 < middle && windowCover(grid, inner + 1 - kWindowBins + 1) >= kOpenShare) ++inner;
        ends.rearGradual = (inner - a) * kAlongBin;
        break;
    }
    // A closing stretch found nearer the rails' common end decides after all.
    if (ends.front) ends.frontUnresolved.reset();
    if (ends.rear) ends.rearUnresolved.reset();
    return ends;
}

double openShareBetween(const PointList& points, const CompartmentSpan& span, double from, double to) {
    const auto grid = stretchGrid(points, span, from, to);
    if (!grid) return 0.0;
    const int windows = grid->alongBins - kWindowBins + 1;
    if (windows <= 0) return 0.0;
    int open = 0;
    for (int a = 0; a < windows; ++a) open += windowCover(*grid, a) < kClosedShare;
    return static_cast<double>(open) / windows;
}

// A side wall's outer face: points within this of the span's side, clear of the rails and
// the floor by kWallMargin.
constexpr double kWallFaceBand = 0.08;
constexpr double kWallMargin = 0.1;
// A break is at least this long (the narrowest cab gaps, 0.1 m, seen obliquely), and several
// times the wall's ordinary gaps between scan lines there, which the wall must show enough of.
constexpr double kShortestWallBreak = 0.05;
constexpr double kBreakOverLineGaps = 3.0;
constexpr double kLineGapQuantile = 0.9;
constexpr std::size_t kMinimumWallPoints = 10;

NearWall nearWallAlong(const PointList& points, const CompartmentSpan& span, double bottom, double from, double to) {
    const double outward = to > from ? 1.0 : -1.0;
    std::vector<double> leftWall, rightWall;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double along = outward * p.dot(span.forward);
        if (along < outward * from || along > outward * to || p.z() < bottom + kWallMargin || p.z() > span.top - kWallMargin)
            continue;
        const double side = p.dot(span.left);
        if (std::abs(side - span.left_) < kWallFaceBand) leftWall.push_back(along);
        else if (std::abs(side - span.right) < kWallFaceBand) rightWall.push_back(along);
    }
    std::vector<double>& wall = leftWall.size() >= rightWall.size() ? leftWall : rightWall;
    NearWall result;
    if (wall.size() < kMinimumWallPoints) return result;
    result.seen = true;
    // Walking outward (`wall` holds along times outward): a wall that stops short of the
    // rails' end has broken off where its points stop.
    std::sort(wall.begin(), wall.end());
    wall.push_back(outward * to);
    std::vector<double> gaps(wall.size() - 1);
    for (std::size_t i = 0; i + 1 < wall.size(); ++i) gaps[i] = wall[i + 1] - wall[i];
    const auto widest = std::max_element(gaps.begin(), gaps.end());
    const double breakLength = *widest;
    const double innerEdge = outward * wall[static_cast<std::size_t>(widest - gaps.begin())];
    *widest = 0.0;
    const double lineGap = quantile(gaps, kLineGapQuantile);
    if (breakLength >= kShortestWallBreak && breakLength >= kBreakOverLineGaps * lineGap) result.breakAt = innerEdge;
    return result;
}

double nearWallPast(const PointList& points, const CompartmentSpan& span, double bottom, double end, double outward,
                    double reach) {
    const NearWall wall = nearWallAlong(points, span, bottom, end, end + outward * reach);
    if (!wall.seen) return 0.0;
    return wall.breakAt ? std::max(0.0, outward * (*wall.breakAt - end)) : reach;
}

double belowRailsShareBetween(const PointList& points, const CompartmentSpan& span, double from, double to) {
    const auto grid = stretchGrid(points, span, from, to);
    if (!grid) return 0.0;
    const auto below = std::count(grid->low.begin(), grid->low.end(), 1);
    return static_cast<double>(below) / grid->alongBins;
}

double longestClosedStretch(const PointList& points, const CompartmentSpan& span) {
    if (span.left_ - span.right < 2 * kRailInset + kSideCell || span.front <= span.rear) return 0.0;
    const Grid grid = highGrid(points, span, 0.0);
    int longest = 0, run = 0;
    for (int a = 0; a < grid.alongBins; ++a) {
        run = windowCover(grid, a) >= kRoofShare ? run + 1 : 0;
        longest = std::max(longest, run);
    }
    return longest * kAlongBin;
}

}  // namespace wltcl::core
