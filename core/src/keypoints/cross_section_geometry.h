#pragma once

// The cross-section fit's own frame and box, shared by its parts (cross_section_fit.cpp,
// rail_reach.cpp); not part of the library's interface.
#include <algorithm>
#include <cstddef>

#include <Eigen/Core>

#include "wltcl/core/keypoints/end_profile.h"

namespace wltcl::core::cross_section {

// A plane, or a rail, needs this many points to be taken for a surface.
inline constexpr std::size_t kMinimumSurfacePoints = 50;

// The vehicle's own frame: forward along the edges on the ground, left, and up.
struct Frame {
    Eigen::Vector3d forward, left, up = Eigen::Vector3d::UnitZ();
    double along(const Eigen::Vector3d& p) const { return p.dot(forward); }
    double side(const Eigen::Vector3d& p) const { return p.dot(left); }
    Eigen::Vector3d point(double a, double s, double h) const { return a * forward + s * left + h * up; }
};

// The compartment box in that frame: sides along `left`, heights, and its ends along `forward`.
struct Box {
    double left = 0, right = 0, bottom = 0, topLeft = 0, topRight = 0, rear = 0, front = 0;
};

inline CompartmentSpan spanOf(const Box& box, const Frame& frame) {
    CompartmentSpan span;
    span.forward = frame.forward;
    span.left = frame.left;
    span.rear = box.rear;
    span.front = box.front;
    span.right = box.right;
    span.left_ = box.left;
    span.top = std::min(box.topLeft, box.topRight);
    return span;
}

// A compartment's top is open along at least this share of a stretch of it (cargo closes some).
inline constexpr double kOpenBeyondCargo = 0.5;

}  // namespace wltcl::core::cross_section
