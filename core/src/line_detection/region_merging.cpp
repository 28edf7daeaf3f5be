#include "wltcl/core/line_detection/region_merging.h"

#include "wltcl/core/line_detection/point_set_pca.h"

#include <algorithm>
#include <cmath>
#include <deque>

namespace wltcl::core {
namespace {

struct PatchStatistics {
    Eigen::Vector3d normal;
    Eigen::Vector3d centroid;
    double scale = 0.0;
    std::vector<std::uint32_t> inliers;
};

PatchStatistics describePatch(const PointList& points, const PointFeatures& features,
                              const Region& patch) {
    PatchStatistics stats;
    const PointSetPca pca = analysePointSet(points, patch);
    stats.normal = pca.normal();
    stats.centroid = pca.mean;
    const Eigen::Vector3d& mean = pca.mean;

    // Robust inliers by the median absolute deviation of the orthogonal distances (MCMD).
    std::vector<double> distances(patch.size());
    for (std::size_t j = 0; j < patch.size(); ++j)
        distances[j] = std::abs((points[patch[j]].cast<double>() - mean).dot(stats.normal));
    std::vector<double> work = distances;
    const double middle = median(work);
    for (auto& value : work) value = std::abs(value - middle);
    const double spread = 1.4826 * median(work) + 1e-6;
    double scaleSum = 0.0;
    for (std::size_t j = 0; j < patch.size(); ++j) {
        if (std::abs(distances[j] - middle) / spread < 2.5) {
            stats.inliers.push_back(patch[j]);
            scaleSum += features.scale[patch[j]];
        }
    }
    stats.scale = stats.inliers.empty() ? 0.0 : 5.0 * scaleSum / stats.inliers.size();
    return stats;
}

// point is among the k nearest of `of` exactly when it is no farther than of's last neighbour
// (ties aside), which avoids scanning of's neighbour list (section 16.13).
bool isNeighbourOf(const PointList& points, const PointFeatures& features, std::uint32_t point,
                   std::uint32_t of) {
    return (points[point] - points[of]).squaredNorm() <= features.reach[of];
}

// For each patch, the patches that share at least minimumAdjacency unique mutual neighbours.
// A per-thread stamp per point counts each neighbour once per patch without sorting.
std::vector<std::vector<int>> findAdjacency(const PointList& points, const PointFeatures& features,
                                            const std::vector<PatchStatistics>& stats,
                                            const std::vector<int>& label,
                                            std::size_t minimumAdjacency) {
    const auto patchCount = static_cast<std::int64_t>(stats.size());
    std::vector<std::vector<int>> adjacent(stats.size());
#pragma omp parallel
    {
        std::vector<int> stamp(points.size(), -1);
        std::vector<std::uint32_t> elsewhere(static_cast<std::size_t>(features.neighbourCount));
        std::vector<std::pair<int, std::size_t>> counts;  // (patch, unique neighbours)
#pragma omp for schedule(dynamic, 16)
        for (std::int64_t i = 0; i < patchCount; ++i) {
            counts.clear();
            for (const std::uint32_t p : stats[static_cast<std::size_t>(i)].inliers) {
                const std::uint32_t* row = features.neighboursOf(p);
                // Most neighbours lie in the same patch; dropping them branch-free first spares
                // the mispredicted branches that would otherwise dominate this loop.
                int outside = 0;
                for (int j = 1; j < features.found[p]; ++j) {
                    elsewhere[outside] = row[j];
                    const int other = label[row[j]];
                    outside += (other >= 0 && other != i) ? 1 : 0;
                }
                for (int o = 0; o < outside; ++o) {
                    const std::uint32_t q = elsewhere[o];
                    const int other = label[q];
                    if (stamp[q] == i) continue;
                    if (!isNeighbourOf(points, features, p, q)) continue;
                    stamp[q] = static_cast<int>(i);
                    auto entry = std::find_if(counts.begin(), counts.end(),
                                              [other](const auto& c) { return c.first == other; });
                    if (entry == counts.end()) counts.emplace_back(other, 1);
                    else ++entry->second;
                }
            }
            std::sort(counts.begin(), counts.end());
            for (const auto& [other, unique] : counts)
                if (unique >= minimumAdjacency) adjacent[static_cast<std::size_t>(i)].push_back(other);
        }
    }
    return adjacent;
}

}  // namespace

double median(std::vector<double>& values) {
    if (values.empty()) return 0.0;
    const std::size_t half = values.size() / 2;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(half), values.end());
    const double upper = values[half];
    if (values.size() % 2 == 1) return upper;
    const double lower = *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(half));
    return 0.5 * (lower + upper);
}

std::vector<Region> mergeRegions(const PointList& points, const PointFeatures& features,
                                 const std::vector<Region>& patches,
                                 const RegionMergingSettings& settings, const Progress& progress) {
    std::vector<PatchStatistics> stats(patches.size());
    const auto patchCount = static_cast<std::int64_t>(patches.size());
#pragma omp parallel for schedule(dynamic, 16)
    for (std::int64_t i = 0; i < patchCount; ++i)
        stats[static_cast<std::size_t>(i)] =
            describePatch(points, features, patches[static_cast<std::size_t>(i)]);
    throwIfCancelled(progress);

    std::vector<int> label(points.size(), -1);
    for (std::size_t i = 0; i < patches.size(); ++i)
        for (const auto index : patches[i]) label[index] = static_cast<int>(i);
    const auto adjacent = findAdjacency(points, features, stats, label, settings.minimumAdjacency);
    throwIfCancelled(progress);

    const double cosAngle = std::cos(settings.angleDegrees * M_PI / 180.0);
    std::vector<std::uint8_t> merged(patches.size(), 0);
    std::vector<Region> planes;
    for (std::size_t starter = 0; starter < patches.size(); ++starter) {
        if (merged[starter]) continue;
        merged[starter] = 1;  // at once, so it can never join its own cluster (section 16.6)
        const PatchStatistics& reference = stats[starter];
        std::vector<std::size_t> cluster{starter};
        std::size_t clusterPoints = patches[starter].size();
        for (std::size_t next = 0; next < cluster.size(); ++next) {
            if (clusterPoints > settings.maximumPlanePoints) break;
            const std::size_t seed = cluster[next];
            for (const int candidate : adjacent[seed]) {
                if (merged[static_cast<std::size_t>(candidate)]) continue;
                const PatchStatistics& other = stats[static_cast<std::size_t>(candidate)];
                const double cosine = std::min(1.0, std::abs(reference.normal.dot(other.normal)));
                const double offset = std::abs(reference.normal.dot(other.centroid - reference.centroid));
                if (cosine <= cosAngle || offset >= stats[seed].scale) continue;
                merged[static_cast<std::size_t>(candidate)] = 1;
                cluster.push_back(static_cast<std::size_t>(candidate));
                clusterPoints += patches[static_cast<std::size_t>(candidate)].size();
            }
        }
        if (clusterPoints <= settings.minimumPlanePoints) continue;
        Region plane;
        plane.reserve(clusterPoints);
        for (const auto member : cluster) plane.insert(plane.end(), patches[member].begin(), patches[member].end());
        planes.push_back(std::move(plane));
    }
    return planes;
}

}  // namespace wltcl::core
