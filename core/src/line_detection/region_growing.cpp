#include "wltcl/core/line_detection/region_growing.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace wltcl::core {
namespace {

// Flattest first, ties in index order (the reference breaks them with a random epsilon).
// A stable least-significant-digit radix sort on the curvature's bits: curvature is never
// negative, and non-negative floats order like their bit patterns. Three 11-bit passes cost
// a fraction of a comparison sort through the curvature array.
std::vector<std::uint32_t> starterOrder(const PointFeatures& features) {
    const std::size_t count = features.curvature.size();
    std::vector<std::uint32_t> keys(count);
    for (std::size_t i = 0; i < count; ++i) {
        const float curvature = features.curvature[i] > 0.0f ? features.curvature[i] : 0.0f;
        std::memcpy(&keys[i], &curvature, sizeof curvature);
    }
    std::vector<std::uint32_t> order(count), sorted(count);
    std::iota(order.begin(), order.end(), 0u);
    constexpr int kDigitBits = 11;
    for (int shift = 0; shift < 32; shift += kDigitBits) {
        std::vector<std::uint32_t> start((1u << kDigitBits) + 1, 0);
        const auto digit = [&](std::uint32_t point) { return (keys[point] >> shift) & ((1u << kDigitBits) - 1); };
        for (const std::uint32_t point : order) ++start[digit(point) + 1];
        std::partial_sum(start.begin(), start.end(), start.begin());
        for (const std::uint32_t point : order) sorted[start[digit(point)]++] = point;
        order.swap(sorted);
    }
    return order;
}

}  // namespace

std::vector<Region> growRegions(const PointList& points, const PointFeatures& features,
                                const RegionGrowingSettings& settings, const Progress& progress) {
    const double cosAngle = std::cos(settings.angleDegrees * M_PI / 180.0);
    const std::vector<std::uint32_t> order = starterOrder(features);
    const auto starters = static_cast<std::size_t>(settings.starterFraction * order.size());
    std::vector<std::uint8_t> used(points.size(), 0);
    std::vector<std::uint32_t> unused(static_cast<std::size_t>(features.neighbourCount));
    std::vector<Region> regions;
    Region region;

    for (std::size_t rank = 0; rank < starters; ++rank) {
        if ((rank & 0x3FFF) == 0) throwIfCancelled(progress);
        const std::uint32_t starter = order[rank];
        if (used[starter]) continue;
        used[starter] = 1;
        region.assign(1, starter);
        const Eigen::Vector3f& starterPoint = points[starter];
        const Eigen::Vector3f& starterNormal = features.normals[starter];
        const float radius = static_cast<float>(settings.radiusFactor) * features.scale[starter];
        const float radiusSquared = radius * radius;

        for (std::size_t next = 0; next < region.size(); ++next) {
            const std::uint32_t seed = region[next];
            const float seedScale = features.scale[seed];
            const std::uint32_t* neighbours = features.neighboursOf(seed);
            // Most neighbours are taken already; skipping them branch-free first spares the
            // mispredicted branches that would otherwise dominate this loop.
            int open = 0;
            for (int j = 1; j < features.found[seed]; ++j) {
                unused[open] = neighbours[j];
                open += used[neighbours[j]] ^ 1;
            }
            for (int u = 0; u < open; ++u) {
                const std::uint32_t candidate = unused[u];
                const Eigen::Vector3f& normal = features.normals[candidate];
                if (std::abs(normal.dot(starterNormal)) < cosAngle) continue;
                const Eigen::Vector3f offset = points[candidate] - starterPoint;
                if (std::abs(offset.dot(normal)) > seedScale) continue;
                if (offset.squaredNorm() > radiusSquared) continue;
                used[candidate] = 1;
                region.push_back(candidate);
            }
        }
        if (region.size() >= settings.minimumSize) {
            regions.push_back(region);
        } else {
            for (const std::uint32_t member : region) used[member] = 0;
        }
    }
    return regions;
}

}  // namespace wltcl::core
