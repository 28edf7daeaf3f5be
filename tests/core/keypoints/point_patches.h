#pragma once

#include "wltcl/core/line_detection/input_preparation.h"

// Hand-made surfaces for the key-point tests: axis-aligned patches of points 4 cm apart.
namespace wltcl::core::test {

constexpr double kPatchStep = 0.04;

// x in [x0, x1], y in [y0, y1] at height z (a floor, a roof, a rail's top).
inline void addLevel(PointList& points, double x0, double x1, double y0, double y1, double z) {
    for (double x = x0; x <= x1 + 1e-9; x += kPatchStep)
        for (double y = y0; y <= y1 + 1e-9; y += kPatchStep)
            points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

// x in [x0, x1], z in [z0, z1] at side y (a fence, a wall).
inline void addWall(PointList& points, double x0, double x1, double y, double z0, double z1) {
    for (double x = x0; x <= x1 + 1e-9; x += kPatchStep)
        for (double z = z0; z <= z1 + 1e-9; z += kPatchStep)
            points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
}

}  // namespace wltcl::core::test
