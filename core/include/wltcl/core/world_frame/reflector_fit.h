#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

struct ReflectorFitSettings {
    double intensityThreshold = 0.0;  // RSSI; 0 picks one from the region's histogram (Otsu)
    double nominalRadius = 0.2;       // the boards' radius, metres
    std::size_t minimumPoints = 10;   // fewer bright points cannot be fitted: an error
    double warnedUncertainty = 0.01;  // a centre less certain than this is a warning, m
    double planeTolerance = 0.03;     // RANSAC plane inlier distance, 2-3 range sigma
    Eigen::Vector3d sensorOrigin = Eigen::Vector3d::Zero();  // scanner position, platform frame
};

struct ReflectorFit {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // platform frame
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    double residual = 0.0;         // RMS distance of the rim points from the fitted circle, m
    double spacing = 0.0;          // median distance between neighbouring board points, m
    double uncertainty = 0.0;      // the centre's sigma: RMS of its error from the fit, m
    double threshold = 0.0;        // the intensity threshold used
    std::size_t pointCount = 0;    // bright board points used
    std::vector<std::string> warnings;
};

// The centre of one round reflective board from the points inside its selection region: the
// bright points (threshold configured or from the histogram), their largest cluster (a
// frustum also holds what lies behind the board), a RANSAC plane, then a circle of the known
// radius on rim points that model the scan pattern (the ends of the sample rows crossing the
// board; the convex hull when no rows can be told apart): a consensus over pairs of rim points
// (RANSAC) picks the inliers, Ceres fits the circle to them. No averaging of the bright points. Throws InputError naming the board.
ReflectorFit fitReflector(const Cloud& cloud, const SelectionRegion& region,
                          const ReflectorFitSettings& settings, const std::string& name);

// Otsu's threshold of 8-bit intensities.
double otsuThreshold(const std::vector<float>& intensities);

}  // namespace wltcl::core
