#pragma once

// How far each top rail's points reach along the box (cross_section_fit.cpp's first step for a
// fence truck): a walk out from each rail's middle that ends where the rail ends, bridging what
// cargo and its shadow hide and stopping where something rises over it.
#include <vector>

#include "cross_section_geometry.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core::cross_section {

// A rail's points lie within this of its side and height.
inline constexpr double kRailHalfBand = 0.06;
// A rail is continuous; a gap this long in its points is the end of it, and what lies beyond at
// the rail's height and side (a cab's rear wall, a pole) is something else.
inline constexpr double kRailGap = 0.5;
// Cargo standing over the rails against a fence can rise over the rail as a cab's wall does,
// when the fence is thin; but past cargo the rail resumes, at its side and height, and runs on,
// while past a cab the vehicle has ended (a cab as high as the fences behind a taller headboard
// lines its roof's edge up with the rail, for a cab's length at most). A riser with a clean run
// of the rail starting within kLongestRiser past it and running on farther than a cab is long
// is cargo, and the walk goes on past it.
inline constexpr double kLongestRiser = 3.0;
inline constexpr double kLongerThanACab = 3.0;

// How far the points of each top rail reach at either end: the shorter of the two (both rails
// still there) and the longer one (at least one rail still there); and whether a rail ended at
// that end where something rose over it.
struct RailReach {
    bool valid = false;
    double frontBoth = 0, rearBoth = 0, frontEither = 0, rearEither = 0;
    bool frontRises = false, rearRises = false;
};

RailReach railReach(const PointList& points, const Frame& frame, const Box& box);

// The points along one top edge (a fence's top rail), by position along the box and offset
// from the rail's side; `above` gets the points standing over the rail at its side (a cab's side
// wall, a headboard taller than the fences): the top rail is the top of its fence, so where
// something rises over it the fence, and the compartment, have ended.
struct BandPoint {
    double along = 0, offset = 0;
    bool operator<(const BandPoint& other) const { return along < other.along; }
};
struct RailBand {
    std::vector<BandPoint> rail, above;  // each sorted along
};

RailBand topBand(const PointList& points, const Frame& frame, double side, double height);

}  // namespace wltcl::core::cross_section
