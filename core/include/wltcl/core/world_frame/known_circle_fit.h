#pragma once

#include <vector>

#include <Eigen/Core>

#include "wltcl/core/world_frame/board_rim.h"

namespace wltcl::core {

struct KnownCircleFit {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // of the centre, m^2
    std::size_t inliers = 0;    // rim points the fit kept
    double residualRms = 0.0;   // of the kept rim points' distances from the circle, m
    double normalisedChiSquare = 0.0;  // per degree of freedom; about 1 when the sigmas are right

    // The centre's RMS error, sqrt(trace of the covariance): the board's sigma.
    double sigma() const;
};

// The circle of known radius through the rim points. Consensus first (every pair of rim points
// gives the two centres at the radius from both; the one with most rim points within three of
// their sigmas wins: exhaustive, so deterministic), then a weighted least-squares fit (Ceres,
// Huber) of the inliers. The covariance comes from the fit's normal equations and is inflated
// by the residuals when they exceed the rim points' sigmas, so that it says how well the points
// pin the centre down, not how well they were hoped to.
KnownCircleFit fitKnownCircle(const std::vector<RimPoint>& rim, double radius);

}  // namespace wltcl::core
