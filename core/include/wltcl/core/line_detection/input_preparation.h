#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "wltcl/core/common/point_types.h"

namespace wltcl::core {

using PointList = std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>>;

struct PreparedInput {
    PointList points;          // finite, unique, in a canonical spatial (Z-order) order
    std::size_t pointsIn = 0;  // as given
    std::size_t nonFiniteDropped = 0;
    std::size_t duplicatesDropped = 0;
};

// Drops NaN/Inf points and exact duplicates (a duplicate has point scale 0, which breaks every
// later threshold) and sorts the rest in Z-order. The sort makes every later stage independent
// of the order the points came in, and keeps neighbours close in memory. With voxelSize > 0 the cloud is first thinned
// to one point (the centroid) per voxel, which evens out the rotating scanner's density.
// Throws InputError when fewer than minimumPoints remain.
PreparedInput prepareInput(const Cloud& cloud, std::size_t minimumPoints, double voxelSize = 0.0);

}  // namespace wltcl::core
