#pragma once

#include <Eigen/Geometry>

namespace wltcl::core {

// How the 2-D LiDAR sits on the platform (calibration.md section 1): R_w = Rz(wz) Ry(wy) Rx(wx)
// and the offset t, in the platform frame O whose y axis is the rotation axis.
struct LidarMounting {
    Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     // (w_x, w_y, w_z), radians
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // (t_x, t_y, t_z), metres

    Eigen::Matrix3d rotationMatrix() const;
};

// Q(phi): the platform's rotation about its y axis.
Eigen::Matrix3d platformRotation(double phi);

// q = r [sin theta, cos theta, 0]: the LiDAR's own point (Lakibeam convention).
Eigen::Vector3d lidarPoint(double range, double theta);

// ^O P = Q(phi) (R_w q + t).
Eigen::Vector3d platformPoint(double range, double theta, double phi, const LidarMounting& mounting);

// (w_x, w_y, w_z) of R = Rz(w_z) Ry(w_y) Rx(w_x).
Eigen::Vector3d eulerAnglesOf(const Eigen::Matrix3d& rotation);

// Moves the two unobservable degrees of freedom (rotation about and shift along the axis,
// calibration.md section 4) to zero: R_y(a) R_w has no pitch, and t_y = 0. Two mountings that
// produce the same clouds up to a global rotation about y and shift along y have the same fixed
// form, so tests and reports compare only (w_x, w_z, t_x, t_z).
LidarMounting fixGauge(const LidarMounting& mounting);

}  // namespace wltcl::core
