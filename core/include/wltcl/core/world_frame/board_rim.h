#pragma once

#include <vector>

#include <Eigen/Core>

namespace wltcl::core {

// A point where a round board's edge was seen, in the board's plane, with the standard
// deviations of where it lies along and across the line of sight from the sensor's foot.
struct RimPoint {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    Eigen::Vector2d alongSight = Eigen::Vector2d::UnitX();  // unit, away from the sensor's foot
    double sigmaAlong = 0.0;
    double sigmaAcross = 0.0;
    // The standard deviation of the point's distance from a circle centred at `centre`: its two
    // uncertainties seen along the circle's normal there.
    double sigmaTowards(const Eigen::Vector2d& centre) const;
};

// Board points in the plane with the angle of each point's ray from the board's normal: one row
// of the scan pattern has one beam angle (the beam sweeps with the platform), so rows are told
// apart by that angle exactly, whatever the range noise.
struct BoardSamples {
    std::vector<Eigen::Vector2d> points;
    std::vector<double> beamAngles;  // radians, one per point
    Eigen::Vector2d sensorFoot = Eigen::Vector2d::Zero();
};

// Rim points that model the scan pattern. Each row is an arc around the sensor's foot crossing
// the disc: its two ends, moved out along the arc by half the row's own step (where the edge lies
// on average, within +-half a step), lie on the rim, so the fit uses the dense direction
// everywhere instead of the sparse one. Across the sight a row end is uncertain by step/sqrt(12);
// along it, by the rows' range noise over the square root of the row's points. Empty when fewer
// than three rows of three points can be told apart.
std::vector<RimPoint> rimFromScanRows(const BoardSamples& samples);

// The fallback without rows: the convex hull's corners moved out by half the point spacing,
// each uncertain by half the spacing.
std::vector<RimPoint> rimFromHull(const std::vector<Eigen::Vector2d>& points, double spacing);

}  // namespace wltcl::core
