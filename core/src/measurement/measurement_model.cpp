#include "wltcl/core/measurement/measurement_model.h"

#include <algorithm>
#include <cmath>

namespace wltcl::core {

Eigen::Matrix3d LidarMounting::rotationMatrix() const {
    return (Eigen::AngleAxisd(rotation.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rotation.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rotation.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Matrix3d platformRotation(double phi) {
    return Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Vector3d lidarPoint(double range, double theta) {
    return {range * std::sin(theta), range * std::cos(theta), 0.0};
}

Eigen::Vector3d platformPoint(double range, double theta, double phi, const LidarMounting& mounting) {
    return platformRotation(phi) * (mounting.rotationMatrix() * lidarPoint(range, theta) + mounting.translation);
}

Eigen::Vector3d eulerAnglesOf(const Eigen::Matrix3d& r) {
    // R = Rz(wz) Ry(wy) Rx(wx), |wy| < 90 deg: the mounting is never that far from upright.
    return {std::atan2(r(2, 1), r(2, 2)), -std::asin(std::clamp(r(2, 0), -1.0, 1.0)), std::atan2(r(1, 0), r(0, 0))};
}

LidarMounting fixGauge(const LidarMounting& mounting) {
    const Eigen::Matrix3d r = mounting.rotationMatrix();
    // R_y(a) R_w: choosing a = atan2(R(2,0), R(0,0)) (0-based) zeroes the combined pitch.
    const double a = std::atan2(r(2, 0), r(0, 0));
    const Eigen::Matrix3d fixedRotation = platformRotation(a) * r;
    LidarMounting fixed;
    fixed.rotation = eulerAnglesOf(fixedRotation);
    fixed.translation = platformRotation(a) * mounting.translation;
    fixed.translation.y() = 0.0;
    return fixed;
}

}  // namespace wltcl::core
