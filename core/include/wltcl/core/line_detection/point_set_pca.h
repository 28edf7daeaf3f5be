#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// Principal components of a set of points: the mean and the covariance's eigen-decomposition
// (divided by the count), eigenvalues ascending, so column 0 is the normal of a planar set and
// column 2 its principal direction.
struct PointSetPca {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Vector3d eigenvalues = Eigen::Vector3d::Zero();
    Eigen::Matrix3d eigenvectors = Eigen::Matrix3d::Identity();

    Eigen::Vector3d normal() const { return eigenvectors.col(0).normalized(); }
    Eigen::Vector3d principalAxis() const { return eigenvectors.col(2).normalized(); }
};

PointSetPca analysePointSet(const PointList& points, const std::uint32_t* indices, std::size_t count);

inline PointSetPca analysePointSet(const PointList& points, const std::vector<std::uint32_t>& indices) {
    return analysePointSet(points, indices.data(), indices.size());
}

}  // namespace wltcl::core
