#include "wltcl/core/keypoints/far_top_rail.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "wltcl/core/common/quantile.h"

namespace wltcl::core {
namespace {

// The two fences of one truck differ in height by less than this.
constexpr double kHeightWindow = 0.5;
// Bands across, and stretches along, in which the far rail is looked for.
constexpr double kBand = 0.08;
constexpr double kBandStep = 0.04;
constexpr double kStretch = 0.25;
constexpr double kBeyondNearRail = 1.0;
// Bands this close across see the same rail (its top is a fence's thickness wide).
constexpr double kSameRail = 0.12;
// A rail seen in this share of the stretches searched at least; slats and cargo hide the rest.
constexpr double kMinimumCover = 0.3;
// The highest points of a rail's stretches lie within this of its height, in this share of them.
constexpr double kRailTopTolerance = 0.05;
constexpr double kConsistentShare = 0.6;
// Above a rail there is open air; a taller wall has points this far above it.
constexpr double kClearance = 0.1;
constexpr double kRisingShare = 0.2;
// Between the rails the top is open: a roof covers this share of the cells, cargo leaves gaps.
constexpr double kMiddleInset = 0.3;
constexpr double kMiddleCell = 0.25;
constexpr double kClosedMiddleShare = 0.5;

struct Stretch {
    double highest = -1e300;
    bool seen = false;
};

struct Candidate {
    TopRail rail;
    double cover = 0;
};

// The stretches along the near rail itself. Beyond its ends a cab or a headboard rises over the
// fences' height, so the open air above the far rail is judged within them.
struct Span {
    int from = 0, to = 0;
    int size() const { return to - from; }
};

// The band [offset, offset + kBand) across from the near rail, towards `toward`: a rail when its
// stretches' highest points agree on a height with nothing rising over them.
std::optional<Candidate> railInBand(const std::vector<Eigen::Vector3d>& local, double offset, int stretches,
                                    double first, const Span& span) {
    std::vector<Stretch> along(static_cast<std::size_t>(stretches));
    std::vector<double> sides;
    for (const auto& p : local) {
        if (p.y() < offset || p.y() >= offset + kBand) continue;
        const int s = std::clamp(static_cast<int>((p.x() - first) / kStretch), 0, stretches - 1);
        along[static_cast<std::size_t>(s)].seen = true;
        along[static_cast<std::size_t>(s)].highest = std::max(along[static_cast<std::size_t>(s)].highest, p.z());
        sides.push_back(p.y());
    }
    std::vector<double> tops, topsAlongNearRail;
    for (int s = 0; s < stretches; ++s) {
        if (!along[static_cast<std::size_t>(s)].seen) continue;
        tops.push_back(along[static_cast<std::size_t>(s)].highest);
        if (s >= span.from && s < span.to) topsAlongNearRail.push_back(tops.back());
    }
    // Seen anywhere in the window: the far rail can run on where the near one's line stopped.
    const double cover = static_cast<double>(tops.size()) / stretches;
    if (cover < kMinimumCover) return std::nullopt;
    std::vector<double> order = tops;
    const double height = quantile(order, 0.5);
    const auto atRail = std::count_if(tops.begin(), tops.end(),
                                      [&](double z) { return std::abs(z - height) <= kRailTopTolerance; });
    const auto rising = std::count_if(topsAlongNearRail.begin(), topsAlongNearRail.end(),
                                      [&](double z) { return z > height + kClearance; });
    if (atRail < kConsistentShare * static_cast<double>(tops.size())) return std::nullopt;
    if (rising > kRisingShare * static_cast<double>(topsAlongNearRail.size())) return std::nullopt;
    Candidate c;
    c.cover = cover;
    c.rail.height = height;
    c.rail.side = quantile(sides, 0.5);
    int firstSeen = stretches, lastSeen = -1;
    for (int s = 0; s < stretches; ++s)
        if (along[static_cast<std::size_t>(s)].seen && std::abs(along[static_cast<std::size_t>(s)].highest - height) <= kRailTopTolerance) {
            firstSeen = std::min(firstSeen, s);
            lastSeen = std::max(lastSeen, s);
        }
    c.rail.first = first + firstSeen * kStretch;
    c.rail.last = first + (lastSeen + 1) * kStretch;
    c.rail.covered = static_cast<double>(atRail) * kStretch;
    return c;
}

// Between the near rail (offset 0) and the far one, at the lower rail's height and above.
bool middleClosed(const std::vector<Eigen::Vector3d>& local, double farOffset, double lowerTop, int stretches,
                  double first) {
    const double from = kMiddleInset, to = farOffset - kMiddleInset;
    if (to <= from) return false;
    const int across = std::max(1, static_cast<int>((to - from) / kMiddleCell));
    std::vector<unsigned char> covered(static_cast<std::size_t>(across * stretches), 0);
    for (const auto& p : local) {
        if (p.y() < from || p.y() >= to || p.z() < lowerTop - kRailTopTolerance) continue;
        const int a = std::clamp(static_cast<int>((p.y() - from) / kMiddleCell), 0, across - 1);
        const int s = std::clamp(static_cast<int>((p.x() - first) / kStretch), 0, stretches - 1);
        covered[static_cast<std::size_t>(s * across + a)] = 1;
    }
    const auto n = std::count(covered.begin(), covered.end(), 1);
    return n > kClosedMiddleShare * static_cast<double>(covered.size());
}

}  // namespace

std::optional<TopRail> findFarTopRail(const PointList& points, const Eigen::Vector3d& forward,
                                      const Eigen::Vector3d& left, const TopRail& nearRail,
                                      const FarRailSearch& search) {
    // The near rail's line can stop short of its fence's ends (far from the scanner, or at cargo
    // standing over it); the far rail is looked for a little beyond.
    const double first = nearRail.first - kBeyondNearRail, last = nearRail.last + kBeyondNearRail;
    const double length = last - first;
    const int stretches = static_cast<int>(std::ceil(length / kStretch));
    const Span span{static_cast<int>(kBeyondNearRail / kStretch),
                    std::max(static_cast<int>(kBeyondNearRail / kStretch) + 1,
                             stretches - static_cast<int>(kBeyondNearRail / kStretch))};
    // The cloud's side of the near rail first: the scanner sees the far fence across the body.
    double sideSum = 0.0;
    for (const auto& point : points) sideSum += point.cast<double>().dot(left);
    const double towardCloud = points.empty() || sideSum / static_cast<double>(points.size()) >= nearRail.side ? 1.0 : -1.0;
    for (const double toward : {towardCloud, -towardCloud}) {
        // Local coordinates: x along, y across away from the near rail, z up.
        std::vector<Eigen::Vector3d> local;
        for (const auto& point : points) {
            const Eigen::Vector3d p = point.cast<double>();
            const double x = p.dot(forward), y = toward * (p.dot(left) - nearRail.side);
            if (x < first || x > last || y < 0.0 || y > search.maximumWidth + kBand) continue;
            if (std::abs(p.z() - nearRail.height) > kHeightWindow + kClearance + 1.0) continue;
            local.emplace_back(x, y, p.z());
        }
        std::vector<Eigen::Vector3d> window;
        for (const auto& p : local)
            if (p.z() >= nearRail.height - kHeightWindow) window.push_back(p);
        // The far fence is the body's outermost surface on that side: among the bands that hold
        // a rail, the farthest, at the band across it whose points cover most of the length.
        std::vector<std::pair<double, Candidate>> found;
        for (double offset = search.minimumWidth - kBand; offset <= search.maximumWidth; offset += kBandStep) {
            auto candidate = railInBand(window, offset, stretches, first, span);
            if (candidate && std::abs(candidate->rail.height - nearRail.height) <= kHeightWindow)
                found.emplace_back(offset, *candidate);
        }
        std::optional<Candidate> best;
        const double farthest = found.empty() ? 0.0 : found.back().first;
        for (const auto& [offset, candidate] : found)
            if (offset >= farthest - kSameRail && (!best || candidate.cover > best->cover)) best = candidate;
        if (!best) continue;
        if (middleClosed(local, best->rail.side, std::min(best->rail.height, nearRail.height), stretches,
                         first))
            continue;
        TopRail rail = best->rail;
        rail.side = nearRail.side + toward * rail.side;
        return rail;
    }
    return std::nullopt;
}

}  // namespace wltcl::core
