#pragma once

#include <Eigen/Core>

namespace wltcl::core {

// A 3-D line segment in metres. Directions are unoriented wherever the algorithms compare them.
struct LineSegment {
    Eigen::Vector3d start = Eigen::Vector3d::Zero();
    Eigen::Vector3d end = Eigen::Vector3d::Zero();

    double length() const { return (end - start).norm(); }
    Eigen::Vector3d midpoint() const { return 0.5 * (start + end); }
    // Unit direction from start to end; zero for a degenerate segment.
    Eigen::Vector3d direction() const {
        const Eigen::Vector3d d = end - start;
        const double n = d.norm();
        return n > 0.0 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::Zero();
    }
    void reverse() { std::swap(start, end); }
};

// Distance from point to the infinite line through the segment.
inline double distanceToLine(const Eigen::Vector3d& point, const LineSegment& line) {
    const Eigen::Vector3d u = line.direction();
    const Eigen::Vector3d v = point - line.start;
    return (v - v.dot(u) * u).norm();
}

// Foot of the perpendicular from point onto the infinite line through the segment.
inline Eigen::Vector3d projectOntoLine(const Eigen::Vector3d& point, const LineSegment& line) {
    const Eigen::Vector3d u = line.direction();
    return line.start + (point - line.start).dot(u) * u;
}

}  // namespace wltcl::core
