#pragma once

#include <cstdint>
#include <vector>

#include "wltcl/core/common/point_array.h"
#include "wltcl/core/common/progress.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// Per-point local shape from PCA over the k nearest neighbours (algorithm.md section 3).
struct PointFeatures {
    int neighbourCount = 0;                  // k, the query point included at position 0
    PointArray<std::uint32_t> neighbours;    // N x k, sorted by distance; short rows padded
    PointArray<std::uint8_t> found;          // neighbours actually found per point
    PointArray<Eigen::Vector3f> normals;     // unit, unoriented
    PointArray<float> curvature;             // lambda3 / (lambda1 + lambda2 + lambda3)
    PointArray<float> scale;                 // distance to the 3rd true neighbour, >= 1e-6 m
    PointArray<float> reach;                 // squared distance to the last neighbour found
    double globalScale = 0.0;                // mean point scale S

    const std::uint32_t* neighboursOf(std::size_t point) const {
        return neighbours.data() + point * static_cast<std::size_t>(neighbourCount);
    }
};

// Exact k-NN of every point (NearestNeighbourSearch) and PCA per neighbourhood, in parallel with
// OpenMP over chunks of consecutive points.
PointFeatures computePointFeatures(const PointList& points, int k, const Progress& progress);

}  // namespace wltcl::core
