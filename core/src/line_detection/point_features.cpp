#include "wltcl/core/line_detection/point_features.h"

#include "wltcl/core/line_detection/nearest_neighbours.h"
#include "wltcl/core/line_detection/point_set_pca.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>

namespace wltcl::core {
namespace {

// Normal and curvature of the neighbourhood; divides by the number actually found (the
// reference divides by k, section 16.1).
void analyseNeighbourhood(const PointList& points, const std::uint32_t* rows, int found,
                          Eigen::Vector3f& normal, float& curvature) {
    const PointSetPca pca = analysePointSet(points, rows, static_cast<std::size_t>(found));
    normal = pca.normal().cast<float>();
    const double total = pca.eigenvalues.sum();
    curvature = total > 0.0 ? static_cast<float>(pca.eigenvalues[0] / total) : 0.0f;
}

// Points per parallel work item; within one, each search starts from its predecessor's answer.
constexpr std::int64_t kChunk = 2048;

}  // namespace

PointFeatures computePointFeatures(const PointList& points, int k, const Progress& progress) {
    const std::size_t count = points.size();
    PointFeatures features;
    features.neighbourCount = k;
    features.neighbours.resize(count * static_cast<std::size_t>(k));
    features.found.resize(count);
    features.normals.resize(count);
    features.curvature.resize(count);
    features.scale.resize(count);
    features.reach.resize(count);

    const NearestNeighbourSearch search(points, k);
    const std::int64_t total = static_cast<std::int64_t>(count);
    const std::int64_t chunks = (total + kChunk - 1) / kChunk;
    // Read and written by every OpenMP thread: atomic, or the compiler may keep it in a register.
    std::atomic<bool> cancelled{false};
    const auto keep = [&](const NeighbourRow& found) {
        const std::size_t i = found.point;
        std::uint32_t* row = features.neighbours.data() + i * static_cast<std::size_t>(k);
        std::copy(found.indices, found.indices + found.found, row);
        std::fill(row + found.found, row + k, row[0]);
        features.found[i] = static_cast<std::uint8_t>(found.found);
        analyseNeighbourhood(points, row, found.found, features.normals[i], features.curvature[i]);
        const int third = std::min(3, found.found - 1);
        features.scale[i] = std::max(1e-6f, std::sqrt(found.squaredDistances[third]));
        features.reach[i] = found.squaredDistances[found.found - 1];
    };
#pragma omp parallel for schedule(dynamic, 1)
    for (std::int64_t chunk = 0; chunk < chunks; ++chunk) {
        if (cancelled.load(std::memory_order_relaxed)) continue;
        if (progress.cancelRequested()) cancelled.store(true, std::memory_order_relaxed);
        const std::int64_t chunkStart = chunk * kChunk;
        search.searchRange(static_cast<std::size_t>(chunkStart),
                           static_cast<std::size_t>(std::min(total, chunkStart + kChunk)), keep);
    }
    throwIfCancelled(progress);
    features.globalScale =
        std::accumulate(features.scale.begin(), features.scale.end(), 0.0) / std::max<std::size_t>(1, count);
    return features;
}

}  // namespace wltcl::core
