#include "rail_reach.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

#include "wltcl/core/common/quantile.h"

namespace wltcl::core::cross_section {
namespace {

// An open top seen sparsely (a cab roof at the far end of the bay) is told from the compartment
// by what shows below the rails along this share of it.
constexpr double kCompartmentShowsBelow = 0.25;

// A longer gap, up to this, is bridged where the rail resumes beside an open top (contiguousReach).
constexpr double kHiddenRailGap = 1.5;
constexpr double kResumedRail = 1.0;
// Points over the rail in a stretch this long (at least this many) end it.
constexpr double kRiseBin = 0.2;
constexpr std::size_t kMinimumRisePoints = 2;
// What rises over the rail counts when it stands in the plane of the wall under it or outside
// it: a cab's side wall runs on up from where the rail's points lie there (a cab may be a few
// centimetres narrower than the fences), while cargo standing above the fences against a fence
// stands inside the fence's thickness.
constexpr double kInsideTolerance = 0.02;
constexpr double kLocalSideReach = 0.25;

std::vector<BandPoint>::const_iterator firstFrom(const std::vector<BandPoint>& points, double along) {
    return std::lower_bound(points.begin(), points.end(), BandPoint{along, 0.0});
}

// How far out the rail band's outermost points lie within kLocalSideReach of `along` (offsets
// times `outward`): the fence's or the cab's outer face there, not cargo just inside it.
double localOuterSide(const std::vector<BandPoint>& rail, double along, double outward) {
    constexpr double kOutermost = 0.9;
    std::vector<double> offsets;
    for (auto it = firstFrom(rail, along - kLocalSideReach); it != rail.end() && it->along <= along + kLocalSideReach; ++it)
        offsets.push_back(it->offset * outward);
    return offsets.empty() ? 0.0 : quantile(offsets, kOutermost);
}

// The rail's run through its middle, with no gap over kRailGap and nothing rising over it: its
// first and last point, and whether the run ended at either because something rose over the rail.
struct RailRun {
    double first = 0, last = 0;
    bool risesAtFirst = false, risesAtLast = false;
};

RailRun contiguousReach(const RailBand& band, double outward, const std::function<bool(double, double)>& openTopBetween) {
    const auto& rail = band.rail;
    // The rail band's outer side is looked up only where enough points stand over the rail at all:
    // along most of a rail nothing does, and the walk visits every rail point.
    auto risesAt = [&](double a) {
        const auto from = firstFrom(band.above, a - 0.5 * kRiseBin);
        const auto to = std::upper_bound(from, band.above.end(), BandPoint{a + 0.5 * kRiseBin, 0.0});
        if (static_cast<std::size_t>(to - from) < kMinimumRisePoints) return false;
        const double outer = localOuterSide(rail, a, outward);
        const auto standing = std::count_if(from, to, [&](const BandPoint& p) { return p.offset * outward > outer - kInsideTolerance; });
        return static_cast<std::size_t>(standing) >= kMinimumRisePoints;
    };
    // A longer gap is bridged where the rail resumes after it and runs on beside an open top:
    // cargo standing between the scanner and the rail hides a stretch of it. (A cab as high as
    // the fences lines up with them too, but its roof closes the top.)
    auto resumesAfter = [&](std::size_t from, int step) {
        const double start = rail[from].along;
        for (std::size_t i = from; ; i += step) {
            const std::size_t next = i + step;
            if (next >= rail.size() || std::abs(rail[next].along - rail[i].along) > kRailGap) return false;
            if (std::abs(rail[next].along - start) >= kResumedRail) return openTopBetween(start, rail[next].along);
        }
    };
    const auto inRange = [&](std::size_t i, int step) { return step > 0 ? i + 1 < rail.size() : i > 0; };
    // From `start` the rail runs clean (no gap over kRailGap, nothing over it) for `length`.
    auto runsCleanFor = [&](std::size_t start, int step, double length) {
        if (risesAt(rail[start].along)) return false;
        for (std::size_t end = start; std::abs(rail[end].along - rail[start].along) < length; end += step) {
            if (!inRange(end, step)) return false;
            const std::size_t next = end + step;
            if (std::abs(rail[next].along - rail[end].along) > kRailGap || risesAt(rail[next].along)) return false;
        }
        return true;
    };
    // Past cargo standing over the rail, or a gap in it (the shadow of cargo standing taller
    // than the fences), the rail resumes and runs on farther than a cab is long; past a cab the
    // vehicle has ended, and a cab as high as the fences lines its roof's edges up with the rail
    // for its length at most.
    auto continues = [&](std::size_t i, int step) {
        if (!inRange(i, step)) return false;
        const std::size_t next = i + step;
        const double gap = std::abs(rail[next].along - rail[i].along);
        return gap <= kRailGap || (gap <= kHiddenRailGap && resumesAfter(next, step)) ||
               (gap <= kLongestRiser && runsCleanFor(next, step, kLongerThanACab));
    };
    // The first rail point at or past `at` (walking by `step`) from which the rail runs clean
    // for kLongerThanACab, within kLongestRiser of `at`.
    auto resumesPastRiser = [&](std::size_t at, int step) -> std::optional<std::size_t> {
        for (std::size_t start = at; std::abs(rail[start].along - rail[at].along) <= kLongestRiser; start += step) {
            if (runsCleanFor(start, step, kLongerThanACab)) return start;
            if (!inRange(start, step)) return std::nullopt;
        }
        return std::nullopt;
    };
    const std::size_t middle = rail.size() / 2;
    std::size_t last = middle, first = middle;
    RailRun run;
    while (continues(last, 1)) {
        if (risesAt(rail[last + 1].along)) {
            if (const auto resumed = resumesPastRiser(last + 1, 1)) {
                last = *resumed;
                continue;
            }
            run.risesAtLast = true;
            break;
        }
        ++last;
    }
    while (continues(first, -1)) {
        if (risesAt(rail[first - 1].along)) {
            if (const auto resumed = resumesPastRiser(first - 1, -1)) {
                first = *resumed;
                continue;
            }
            run.risesAtFirst = true;
            break;
        }
        --first;
    }
    run.first = rail[first].along;
    run.last = rail[last].along;
    return run;
}

}  // namespace

RailBand topBand(const PointList& points, const Frame& frame, double side, double height) {
    constexpr double kClearance = 0.15;
    RailBand band;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point.cast<double>();
        const double offset = frame.side(p) - side;
        if (std::abs(offset) >= kRailHalfBand) continue;
        if (std::abs(p.z() - height) < kRailHalfBand) band.rail.push_back({frame.along(p), offset});
        else if (p.z() > height + kClearance) band.above.push_back({frame.along(p), offset});
    }
    std::sort(band.rail.begin(), band.rail.end());
    std::sort(band.above.begin(), band.above.end());
    return band;
}

RailReach railReach(const PointList& points, const Frame& frame, const Box& box) {
    const RailBand left = topBand(points, frame, box.left, box.topLeft);
    const RailBand right = topBand(points, frame, box.right, box.topRight);
    RailReach reach;
    if (left.rail.size() < kMinimumSurfacePoints || right.rail.size() < kMinimumSurfacePoints) return reach;
    const CompartmentSpan span = spanOf(box, frame);
    const auto openTopBetween = [&](double from, double to) {
        return openShareBetween(points, span, from, to) >= kOpenBeyondCargo &&
               belowRailsShareBetween(points, span, from, to) >= kCompartmentShowsBelow;
    };
    const RailRun leftRun = contiguousReach(left, 1.0, openTopBetween);
    const RailRun rightRun = contiguousReach(right, -1.0, openTopBetween);
    reach.valid = true;
    reach.frontBoth = std::min(leftRun.last, rightRun.last);
    reach.frontEither = std::max(leftRun.last, rightRun.last);
    reach.rearBoth = std::max(leftRun.first, rightRun.first);
    reach.rearEither = std::min(leftRun.first, rightRun.first);
    reach.frontRises = leftRun.risesAtLast || rightRun.risesAtLast;
    reach.rearRises = leftRun.risesAtFirst || rightRun.risesAtFirst;
    return reach;
}

}  // namespace wltcl::core::cross_section
