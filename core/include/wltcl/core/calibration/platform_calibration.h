#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

struct CalibrationSettings {
    LidarMounting initial;               // starting guess; its w_y and t_y are held there
    double robustLoss = 0.03;            // Huber scale, about 3 range sigma
    std::size_t minimumBoardPoints = 50;
    double maximumAxisCosine = 0.9;      // a board whose normal is this close to the axis is useless
    AssemblySettings assembly;
    // Planarity only: fewer than 3 boards or a short sweep. w_x, w_z stay within 3 deg and t_x, t_z
    // within 5 cm of the starting guess, a weak prior keeps the free directions there, no
    // covariance is claimed (sigma NaN): the result only promises flatter boards.
    bool planarityOnly = false;
};

struct BoardReport {
    std::size_t points = 0;
    double rmsBefore = 0.0, rmsAfter = 0.0;          // point-to-plane, metres
    double overlapBefore = 0.0, overlapAfter = 0.0;  // RMS distance between the two half-sweeps' planes
};

struct CalibrationResult {
    LidarMounting mounting;                      // gauge held: w_y and t_y as configured
    std::array<double, 4> sigma{};               // 1-sigma of w_x, w_z (rad), t_x, t_z (m)
    std::vector<BoardReport> boards;
    double rmsBefore = 0.0, rmsAfter = 0.0;
    double overlapBefore = 0.0, overlapAfter = 0.0;
    int iterations = 0;
    std::vector<std::string> held = {"w_y", "t_y"};
    bool observable = true;  // false in planarity-only mode
    Eigen::Vector3d rotationStage = Eigen::Vector3d::Zero();  // w after the line-direction stage
};

// Kang & Doh's plane-based calibration with Ceres (calibration.md sections 3 and 5): first the
// rotation alone from the scan lines' directions on the boards (each perpendicular to its board's
// normal), then one joint problem with a point-to-plane residual per board point and its own
// platform angle, w and t with w_y and t_y held (they are unobservable: rotation about and shift
// along the axis), a unit normal and an offset per board, Huber loss. Boards are the points inside each region of the cloud
// assembled with the initial guess, pooled over all sweeps. Throws InputError for too few
// points, boards facing along the axis, or a rank-deficient covariance, naming the problem.
CalibrationResult calibratePlatform(const std::vector<RawSweep>& sweeps, const std::vector<SelectionRegion>& boards,
                                    const CalibrationSettings& settings);

// The calibration file: id, time, parameters, their 1-sigma, what is held, and the report.
std::string calibrationToJson(const CalibrationResult& result, const std::string& id, const std::string& created);


}  // namespace wltcl::core
