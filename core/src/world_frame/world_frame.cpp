#include "wltcl/core/world_frame/world_frame.h"

#include <Eigen/SVD>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <initializer_list>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

// Tolerances of the quality report (algorithm.md 18.6): what a bay laid out with a tape measure
// holds; the boards' sigmas widen them.
constexpr double kSideTolerance = 0.05;
constexpr double kDiagonalTolerance = 0.03;
constexpr double kAngleTolerance = 1.0;
constexpr double kPlanarityTolerance = 0.01;

Eigen::Vector3d planeNormal(const std::array<Eigen::Vector3d, 4>& p) {
    const Eigen::Vector3d mean = 0.25 * (p[0] + p[1] + p[2] + p[3]);
    Eigen::Matrix<double, 4, 3> centred;
    for (int i = 0; i < 4; ++i) centred.row(i) = (p[static_cast<std::size_t>(i)] - mean).transpose();
    const Eigen::JacobiSVD<Eigen::Matrix<double, 4, 3>> svd(centred, Eigen::ComputeFullV);
    return svd.matrixV().col(2).normalized();
}

// Three sigma of the difference of two distances, each between two boards: a centre's 2-D RMS
// sigma puts sigma / sqrt(2) along any one direction.
double allowance(std::initializer_list<double> sigmas, double tolerance) {
    double squares = 0.0;
    for (const double sigma : sigmas) squares += 0.5 * sigma * sigma;
    return std::max(tolerance, 3.0 * std::sqrt(squares));
}

void report(const std::array<Eigen::Vector3d, 4>& p, const Eigen::Vector3d& z, const std::array<double, 4>& sigma,
            WorldFrame& frame) {
    for (std::size_t i = 0; i < 4; ++i) {
        frame.sides[i] = (p[(i + 1) % 4] - p[i]).norm();
        const Eigen::Vector3d a = p[(i + 3) % 4] - p[i], b = p[(i + 1) % 4] - p[i];
        frame.cornerAngles[i] = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
    }
    frame.diagonals = {(p[2] - p[0]).norm(), (p[3] - p[1]).norm()};
    const Eigen::Vector3d mean = 0.25 * (p[0] + p[1] + p[2] + p[3]);
    double squares = 0.0;
    for (const auto& q : p) squares += std::pow((q - mean).dot(z), 2);
    frame.planarityRms = std::sqrt(squares / 4.0);
    char text[200];
    const double sideAllowance = allowance({sigma[0], sigma[1], sigma[2], sigma[3]}, kSideTolerance);
    if (std::abs(frame.sides[0] - frame.sides[2]) > sideAllowance || std::abs(frame.sides[1] - frame.sides[3]) > sideAllowance) {
        std::snprintf(text, sizeof text, "opposite sides differ: %.3f / %.3f m and %.3f / %.3f m", frame.sides[0],
                      frame.sides[2], frame.sides[1], frame.sides[3]);
        frame.warnings.push_back(text);
    }
    frame.diagonalDifference = std::abs(frame.diagonals[0] - frame.diagonals[1]);
    frame.diagonalAllowance = allowance({sigma[0], sigma[1], sigma[2], sigma[3]}, kDiagonalTolerance);
    if (frame.diagonalDifference > frame.diagonalAllowance) {
        std::snprintf(text, sizeof text,
                      "the diagonals differ by %.1f cm, more than the boards' uncertainty and the layout allow "
                      "(%.1f cm): a board is off its corner, or its centre was mismeasured",
                      100 * frame.diagonalDifference, 100 * frame.diagonalAllowance);
        frame.warnings.push_back(text);
    }
    for (std::size_t i = 0; i < 4; ++i)
        if (std::abs(frame.cornerAngles[i] - 90.0) > kAngleTolerance) {
            std::snprintf(text, sizeof text, "corner P%zu is %.2f deg, not 90", i + 1, frame.cornerAngles[i]);
            frame.warnings.push_back(text);
        }
    if (frame.planarityRms > kPlanarityTolerance) {
        std::snprintf(text, sizeof text, "the boards are %.1f cm RMS off one plane", 100 * frame.planarityRms);
        frame.warnings.push_back(text);
    }
}

}  // namespace

WorldFrame buildWorldFrame(const std::array<Eigen::Vector3d, 4>& p, const Eigen::Vector3d& sensorOrigin,
                           const std::array<double, 4>& sigmas) {
    for (std::size_t i = 0; i < 4; ++i)
        for (std::size_t j = i + 1; j < 4; ++j)
            if ((p[i] - p[j]).norm() < 0.5)
                throw InputError("boards P" + std::to_string(i + 1) + " and P" + std::to_string(j + 1) +
                                 " are less than 0.5 m apart");
    Eigen::Vector3d z = planeNormal(p);
    if (z.dot(sensorOrigin - p[0]) < 0.0) z = -z;
    Eigen::Vector3d x = (p[1] - p[0]) - (p[1] - p[0]).dot(z) * z;
    if (x.norm() < 1e-6) throw InputError("boards P1 and P2 do not span a direction");
    x.normalize();
    const Eigen::Vector3d y = z.cross(x);
    if ((p[3] - p[0]).dot(y) <= 0.0)
        throw InputError(
            "boards given in the wrong order: P4 must lie to the left of P1 -> P2 seen from above "
            "(number the corners counter-clockwise: P1 origin, P2 along the length, P3 diagonal, P4 "
            "along the width)");

    WorldFrame frame;
    Eigen::Matrix3d rotation;
    rotation.col(0) = x;
    rotation.col(1) = y;
    rotation.col(2) = z;
    frame.platformFromWorld.linear() = rotation;
    frame.platformFromWorld.translation() = p[0];
    frame.worldFromPlatform = frame.platformFromWorld.inverse();
    frame.parkingLength = (p[1] - p[0]).norm();
    frame.parkingWidth = (p[3] - p[0]).norm();
    report(p, z, sigmas, frame);
    return frame;
}

}  // namespace wltcl::core
