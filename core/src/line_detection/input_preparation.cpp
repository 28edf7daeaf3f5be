#include "wltcl/core/line_detection/input_preparation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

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

// Z-order (Morton) sort on a 5 cm grid, exact coordinates breaking ties: neighbours in space
// become neighbours in memory, which roughly halves the cost of the k-NN queries, and the order
// still depends only on the points, not on the order they came in.
void sortSpatially(PointList& points) {
    if (points.empty()) return;
    Eigen::Vector3f lowest = points.front();
    for (const auto& p : points) lowest = lowest.cwiseMin(p);
    constexpr float kCell = 0.05f;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3f cell = (points[i] - lowest) / kCell;
        keys[i] = {spreadBits(static_cast<std::uint64_t>(cell.x())) |
                       spreadBits(static_cast<std::uint64_t>(cell.y())) << 1 |
                       spreadBits(static_cast<std::uint64_t>(cell.z())) << 2,
                   static_cast<std::uint32_t>(i)};
    }
    std::sort(keys.begin(), keys.end(), [&](const auto& a, const auto& b) {
        if (a.first != b.first) return a.first < b.first;
        return lexicographicLess(points[a.second], points[b.second]);
    });
    PointList sorted(points.size());
    for (std::size_t i = 0; i < keys.size(); ++i) sorted[i] = points[keys[i].second];
    points.swap(sorted);
}

PointList thinToVoxelCentroids(const PointList& points, double voxelSize) {
    struct Sum {
        Eigen::Vector3d total = Eigen::Vector3d::Zero();
        int count = 0;
    };
    auto key = [voxelSize](const Eigen::Vector3f& p) {
        const auto cell = [voxelSize](float v) {
            return static_cast<std::int64_t>(std::floor(v / voxelSize)) & 0x1FFFFF;
        };
        return (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
    };
    std::unordered_map<std::int64_t, Sum> voxels;
    voxels.reserve(points.size());
    for (const auto& p : points) {
        auto& sum = voxels[key(p)];
        sum.total += p.cast<double>();
        ++sum.count;
    }
    PointList thinned;
    thinned.reserve(voxels.size());
    for (const auto& [cell, sum] : voxels) thinned.push_back((sum.total / sum.count).cast<float>());
    return thinned;
}

}  // namespace

PreparedInput prepareInput(const Cloud& cloud, std::size_t minimumPoints, double voxelSize) {
    PreparedInput prepared;
    prepared.pointsIn = cloud.size();
    prepared.points.reserve(cloud.size());
    for (const auto& point : cloud) {
        if (std::isfinite(point.x) && std::isfinite(point.y) && std::isfinite(point.z))
            prepared.points.emplace_back(point.x, point.y, point.z);
        else
            ++prepared.nonFiniteDropped;
    }
    if (voxelSize > 0.0) prepared.points = thinToVoxelCentroids(prepared.points, voxelSize);

    std::sort(prepared.points.begin(), prepared.points.end(), lexicographicLess);
    const auto unique = std::unique(prepared.points.begin(), prepared.points.end());
    const auto finite = prepared.points.size();
    prepared.points.erase(unique, prepared.points.end());
    if (voxelSize <= 0.0) prepared.duplicatesDropped = finite - prepared.points.size();
    sortSpatially(prepared.points);

    if (prepared.points.size() < minimumPoints)
        throw InputError("the cloud has " + std::to_string(prepared.points.size()) +
                         " usable points (" + std::to_string(prepared.nonFiniteDropped) +
                         " not finite, " + std::to_string(prepared.duplicatesDropped) +
                         " duplicates); at least " + std::to_string(minimumPoints) +
                         " are needed");
    return prepared;
}

}  // namespace wltcl::core
