#pragma once

#include <optional>

#include <Eigen/Core>

#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// A top rail in the vehicle's frame: its position across (side, along `left`), its height,
// where its points run along `forward`, and how much of that run they cover.
struct TopRail {
    double side = 0, height = 0, first = 0, last = 0, covered = 0;
};

struct FarRailSearch {
    double minimumWidth = 1.4, maximumWidth = 2.8;  // between the two rails
};

// The far fence's top rail from the points, when the line detector found only the near one.
// Seen from 3.3 m beside the truck, a slatted far fence or one hidden behind cargo breaks into
// pieces too small for a plane, but its top still shows: a band of points, one compartment
// width across from the near rail, whose highest points in every stretch lie at one height
// with open air above them. Cargo against the fence has no common top; a neighbour's wall
// rises on above it; a van's roof closes the space between the two. Empty when no such band
// is in sight.
std::optional<TopRail> findFarTopRail(const PointList& points, const Eigen::Vector3d& forward,
                                      const Eigen::Vector3d& left, const TopRail& nearRail,
                                      const FarRailSearch& search);

}  // namespace wltcl::core
