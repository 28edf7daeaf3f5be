#include "wltcl/core/line_detection/point_set_pca.h"

#include <Eigen/Eigenvalues>

namespace wltcl::core {

PointSetPca analysePointSet(const PointList& points, const std::uint32_t* indices, std::size_t count) {
    PointSetPca pca;
    if (count == 0) return pca;
    for (std::size_t i = 0; i < count; ++i) pca.mean += points[indices[i]].cast<double>();
    pca.mean /= static_cast<double>(count);
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < count; ++i) {
        const Eigen::Vector3d d = points[indices[i]].cast<double>() - pca.mean;
        covariance.noalias() += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(covariance / static_cast<double>(count));
    pca.eigenvalues = solver.eigenvalues().cwiseMax(0.0);
    pca.eigenvectors = solver.eigenvectors();
    return pca;
}

}  // namespace wltcl::core
