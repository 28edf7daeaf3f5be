#pragma once

#include <Eigen/Geometry>
#include <array>
#include <random>

#include "wltcl/core/common/point_types.h"

namespace wltcl::testing {

// An ideal open fence compartment sampled on a regular grid, in the world frame: inner corners
// at x in {0, length}, y in {0, width}, z in {floor, floor + height}; floor, both side fences
// and the headboard at x = length, plus an optional cab beyond it. With wall > 0 the fences
// also show their outer faces, `wall` outside, reaching 0.1 m below the floor.
struct OpenBox {
    double length = 6.0, width = 2.3, height = 0.8, floor = 1.2;
    double spacing = 0.03, noise = 0.0, wall = 0.0;
    bool cab = true;
};

core::Cloud sampleOpenBox(const OpenBox& box, std::uint64_t seed = 1);

// K1..K8 of the box (front = the cab side, +x).
std::array<Eigen::Vector3d, 8> openBoxKeyPoints(const OpenBox& box);

core::Cloud transformed(const core::Cloud& cloud, const Eigen::Isometry3d& motion);
core::Cloud shuffled(const core::Cloud& cloud, std::uint64_t seed);

// One cloud point.
core::Point pointAt(double x, double y, double z, float intensity = 0.0f);

// A flat square patch of the plane z = height, side `size`, grid spacing `spacing`.
core::Cloud horizontalPatch(double size, double spacing, double height);

}  // namespace wltcl::testing
