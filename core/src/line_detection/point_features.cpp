#include "wltcl/core/line_detection/point_features.h"

#include "wltcl/core/line_detection/point_set_pca.h"

// Equal distances go to the lower index, so neighbour lists do not depend on the tree's
// visiting order.
#define NANOFLANN_FIRST_MATCH
#include <nanoflann.hpp>

#include <algorithm>
#include <numeric>

namespace wltcl::core {
namespace {

struct PointListAdaptor {
    const PointList& points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    float kdtree_get_pt(std::size_t index, std::size_t dimension) const {
        return points[index][static_cast<Eigen::Index>(dimension)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<float, PointListAdaptor>, PointListAdaptor, 3, std::uint32_t>;

// Normal and curvature of the neighbourhood; divides by the number actually found (the
// reference divides by k, section 16.1).
void analyseNeighbourhood(const PointList& points, const std::uint32_t* rows, int found,
                          Eigen::Vector3f& normal, float& curvature) {
    const PointSetPca pca = analysePointSet(points, rows, static_cast<std::size_t>(found));
    normal = pca.normal().cast<float>();
    const double total = pca.eigenvalues.sum();
    curvature = total > 0.0 ? static_cast<float>(pca.eigenvalues[0] / total) : 0.0f;
}

// Points per parallel work item; within one, each query starts from its predecessor's answer.
constexpr std::int64_t kChunk = 2048;

// Exact k-NN of point i, warm-started from the previous (Z-order adjacent, so nearby) point's
// neighbours: the largest distance from i to them bounds i's k-th neighbour distance, since
// those are k points, so the kd-tree search prunes with that bound from its first step.
int searchWarm(const KdTree& tree, const PointList& points, std::size_t i, int k,
               const std::uint32_t* previous, int previousFound, std::uint32_t* row, float* distances) {
    nanoflann::KNNResultSet<float, std::uint32_t> best(static_cast<std::size_t>(k));
    best.init(row, distances);
    if (previous && previousFound == k) {
        float bound = 0.0f;
        const Eigen::Vector3f& p = points[i];
        for (int j = 0; j < k; ++j) bound = std::max(bound, (points[previous[j]] - p).squaredNorm());
        // A hair wider, so rounding can never drop the k-th neighbour itself.
        distances[k - 1] = bound * 1.0001f + 1e-12f;
    }
    tree.findNeighbors(best, points[i].data(), nanoflann::SearchParams());
    return static_cast<int>(best.size());
}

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

    const PointListAdaptor adaptor{points};
    KdTree tree(3, adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree.buildIndex();

    const std::int64_t total = static_cast<std::int64_t>(count);
    const std::int64_t chunks = (total + kChunk - 1) / kChunk;
    bool cancelled = false;
#pragma omp parallel
    {
        std::vector<float> distances(static_cast<std::size_t>(k));
#pragma omp for schedule(dynamic, 1)
        for (std::int64_t chunk = 0; chunk < chunks; ++chunk) {
          const std::int64_t chunkStart = chunk * kChunk;
          const std::int64_t chunkEnd = std::min(total, chunkStart + kChunk);
          for (std::int64_t i = chunkStart; i < chunkEnd; ++i) {
            if (cancelled) continue;
            if ((i & 0xFFFF) == 0 && progress.cancelRequested()) cancelled = true;
            std::uint32_t* row = features.neighbours.data() + i * k;
            const std::uint32_t* previous =
                (i > chunkStart) ? features.neighbours.data() + (i - 1) * k : nullptr;
            const auto found = searchWarm(tree, points, static_cast<std::size_t>(i), k, previous,
                                          features.found[static_cast<std::size_t>(i > 0 ? i - 1 : 0)],
                                          row, distances.data());
            std::fill(row + found, row + k, row[0]);
            features.found[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(found);
            analyseNeighbourhood(points, row, found, features.normals[static_cast<std::size_t>(i)],
                                 features.curvature[static_cast<std::size_t>(i)]);
            const int third = std::min(3, found - 1);
            features.scale[static_cast<std::size_t>(i)] =
                std::max(1e-6f, std::sqrt(distances[static_cast<std::size_t>(third)]));
            features.reach[static_cast<std::size_t>(i)] = distances[static_cast<std::size_t>(found - 1)];
          }
        }
    }
    throwIfCancelled(progress);
    features.globalScale =
        std::accumulate(features.scale.begin(), features.scale.end(), 0.0) / std::max<std::size_t>(1, count);
    return features;
}

}  // namespace wltcl::core
