#include "wltcl/core/line_detection/input_preparation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/common/point_array.h"

namespace wltcl::core {
namespace {

// Z-order cell of 5 cm for the plain path: fine enough to keep neighbours together in memory.
constexpr double kOrderCell = 0.05;

bool lexicographicLess(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    if (a.x() != b.x()) return a.x() < b.x();
    if (a.y() != b.y()) return a.y() < b.y();
    return a.z() < b.z();
}

// Spreads the low 21 bits of v so that two zero bits follow each.
std::uint64_t spreadBits(std::uint64_t v) {
    v &= 0x1FFFFF;
    v = (v | v << 32) & 0x1F00000000FFFFull;
    v = (v | v << 16) & 0x1F0000FF0000FFull;
    v = (v | v << 8) & 0x100F00F00F00F00Full;
    v = (v | v << 4) & 0x10C30C30C30C30C3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
}

struct KeyedPoint {
    std::uint64_t key;
    Eigen::Vector3f point;
};

// Stable least-significant-digit radix sort by key, 11 bits a pass, over only as many passes
// as the largest key needs (a truck's cells need about 40 bits): several times faster than a
// comparison sort of 24-byte records.
void sortByKey(PointArray<KeyedPoint>& keyed) {
    std::uint64_t largest = 0;
    for (const auto& entry : keyed) largest = std::max(largest, entry.key);
    constexpr int kDigitBits = 11;
    constexpr std::uint64_t kDigitMask = (1u << kDigitBits) - 1;
    PointArray<KeyedPoint> sorted(keyed.size());
    for (int shift = 0; shift < 64 && (largest >> shift) != 0; shift += kDigitBits) {
        std::vector<std::size_t> start(kDigitMask + 2, 0);
        for (const auto& entry : keyed) ++start[((entry.key >> shift) & kDigitMask) + 1];
        for (std::size_t d = 1; d < start.size(); ++d) start[d] += start[d - 1];
        for (const auto& entry : keyed) sorted[start[(entry.key >> shift) & kDigitMask]++] = entry;
        keyed.swap(sorted);
    }
}

// Z-order (Morton) keys of the cells of size `cell`: neighbours in space become neighbours in
// memory, which roughly halves the cost of the k-NN queries. Sorted by key, then coordinates,
// so the order depends only on the points, not on the order they came in.
PointArray<KeyedPoint> sortInZOrder(const PointArray<Eigen::Vector3f>& points, double cell) {
    PointArray<KeyedPoint> keyed(points.size());
    if (points.empty()) return keyed;
    Eigen::Vector3f lowest = points.front();
    for (const auto& p : points) lowest = lowest.cwiseMin(p);
    const float scale = static_cast<float>(1.0 / cell);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3f c = (points[i] - lowest) * scale;
        keyed[i] = {spreadBits(static_cast<std::uint64_t>(c.x())) | spreadBits(static_cast<std::uint64_t>(c.y())) << 1 |
                        spreadBits(static_cast<std::uint64_t>(c.z())) << 2,
                    points[i]};
    }
    sortByKey(keyed);
    // Points sharing a cell: in coordinate order, whatever order they came in.
    for (std::size_t begin = 0; begin < keyed.size();) {
        std::size_t end = begin + 1;
        while (end < keyed.size() && keyed[end].key == keyed[begin].key) ++end;
        if (end - begin > 1) {
            std::sort(keyed.begin() + static_cast<std::ptrdiff_t>(begin), keyed.begin() + static_cast<std::ptrdiff_t>(end),
                      [](const KeyedPoint& a, const KeyedPoint& b) { return lexicographicLess(a.point, b.point); });
        }
        begin = end;
    }
    return keyed;
}

}  // namespace

PreparedInput prepareInput(const Cloud& cloud, std::size_t minimumPoints, double voxelSize) {
    PreparedInput prepared;
    prepared.pointsIn = cloud.size();
    PointArray<Eigen::Vector3f> finite;
    finite.reserve(cloud.size());
    for (const auto& point : cloud) {
        if (std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z))
            finite.emplace_back(point.x, point.y, point.z);
        else
            ++prepared.nonFiniteDropped;
    }
    // One sort serves both paths: with thinning, the points of one voxel are adjacent and become
    // their centroid; without, exact duplicates are adjacent and are dropped.
    const PointArray<KeyedPoint> keyed = sortInZOrder(finite, voxelSize > 0.0 ? voxelSize : kOrderCell);
    prepared.points.reserve(keyed.size());
    for (std::size_t begin = 0; begin < keyed.size();) {
        std::size_t end = begin + 1;
        if (voxelSize > 0.0) {
            Eigen::Vector3d sum = keyed[begin].point.cast<double>();
            while (end < keyed.size() && keyed[end].key == keyed[begin].key) sum += keyed[end++].point.cast<double>();
            prepared.points.push_back((sum / static_cast<double>(end - begin)).cast<float>());
        } else {
            while (end < keyed.size() && keyed[end].point == keyed[begin].point) ++end;
            prepared.duplicatesDropped += end - begin - 1;
            prepared.points.push_back(keyed[begin].point);
        }
        begin = end;
    }
    if (prepared.points.size() < minimumPoints)
        throw InputError("the cloud has " + std::to_string(prepared.points.size()) + " usable points (" +
                         std::to_string(prepared.nonFiniteDropped) + " not finite, " +
                         std::to_string(prepared.duplicatesDropped) + " duplicates); at least " +
                         std::to_string(minimumPoints) + " are needed");
    return prepared;
}

}  // namespace wltcl::core
