#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace wltcl::core {

// The world frame A of the loading bay from the four reflector centres P1..P4 in the platform
// frame O (algorithm.md section 18, with the paper's formula errors corrected): origin P1,
// Z the normal of the plane through the four, pointing towards the scanner, X along P2 - P1 in
// that plane, Y = Z x X.
struct WorldFrame {
    Eigen::Isometry3d worldFromPlatform = Eigen::Isometry3d::Identity();  // ^A_O T
    Eigen::Isometry3d platformFromWorld = Eigen::Isometry3d::Identity();  // ^O_A T
    double parkingLength = 0.0;  // X_max = |P2 - P1|
    double parkingWidth = 0.0;   // Y_max = |P4 - P1|
    // Quality report: the four sides (P1P2, P2P3, P3P4, P4P1), both diagonals, the four corner
    // angles in degrees and the RMS distance of the centres from their plane.
    std::array<double, 4> sides{};
    std::array<double, 2> diagonals{};
    std::array<double, 4> cornerAngles{};
    double planarityRms = 0.0;
    // The diagonals of a rectangle are equal. How far they differ, and how far the boards'
    // sigmas let them differ by measurement alone (three sigma of the difference, at least the
    // layout tolerance of a tape-measured bay).
    double diagonalDifference = 0.0;
    double diagonalAllowance = 0.0;
    std::vector<std::string> warnings;
};

// sensorOrigin is the scanner's position in the platform frame (its origin); sigmas are the
// boards' centre sigmas (ReflectorFit::uncertainty), which widen the checks on sides and
// diagonals. Throws InputError "boards given in the wrong order" when P4 is not to the left of
// P1 -> P2 seen from above, and for coincident or collinear centres.
WorldFrame buildWorldFrame(const std::array<Eigen::Vector3d, 4>& centres,
                           const Eigen::Vector3d& sensorOrigin = Eigen::Vector3d::Zero(),
                           const std::array<double, 4>& sigmas = {});

}  // namespace wltcl::core
