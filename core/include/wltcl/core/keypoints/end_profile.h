#pragma once

#include <optional>

#include <Eigen/Core>

#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// The open compartment between its two top rails, in the vehicle frame (along = forward,
// side = left, heights above the ground).
// A surface that closes the compartment's top (a headboard, a gate, a roof) reaches the rails'
// height within this; cargo usually stays below it.
inline constexpr double kClosingSurfaceBelowRails = 0.10;

struct CompartmentSpan {
    Eigen::Vector3d forward, left;
    double rear = 0, front = 0;  // along
    double right = 0, left_ = 0; // side (right < left_)
    double top = 0;              // the lower of the two rails
    // Where the points of both rails still reach (along): a closing stretch with both rails
    // running on well beyond it is cargo standing in a compartment that goes on.
    double bothRailsFront = 1e300, bothRailsRear = -1e300;
    // Where the points of at least one rail still reach: a closing stretch with the top opening
    // again after it, for longer than a cab's gap, and closing again where that rail ends, is
    // cargo, and the second closing face (a gate, a headboard) ends the compartment.
    double eitherRailFront = -1e300, eitherRailRear = 1e300;
};

// Where the compartment's open top ends, walking out from its middle: the first stretch along
// the box where points at or above the rails cover nearly the whole width between them. An open
// compartment has nothing there but cargo; a headboard, a rear gate, a cab roof or a van roof
// closes it. The rails of a fence truck often run on past the compartment (a cab whose side
// walls line up with the fences, a headboard taller than the fences), so their extent alone
// stretches an end by a cab's length; this profile is the independent evidence that cuts it.
struct ClosedEnds {
    std::optional<double> front, rear;  // along, the inner edge of the closing stretch
    // How far inside that edge the top is already partly closed (windows covered over at least
    // the open share): a headboard closes it at once, a roof seen sparsely (a tall cab's at the
    // far end of the bay) gradually, its edge uncertain by as much.
    double frontGradual = 0.0, rearGradual = 0.0;
    bool middleOpen = false;            // the middle itself is open (else: not a fence body)
    // A closing stretch taken for cargo (both rails run on past it) that stays closed up to
    // where the rails end, with no open top after it: a cab roof as high as the fences, whose
    // sides line up with them, looks like that, and so does cargo against the end. Where it
    // starts (along), when no end was found on that side.
    std::optional<double> frontUnresolved, rearUnresolved;
};

ClosedEnds findClosedEnds(const PointList& points, const CompartmentSpan& span);

// The share of the stretch between `from` and `to` (along, either order) whose top is open:
// 15 cm windows with points at or above the rails over less than 70 % of the width. Behind
// cargo standing across the compartment the top opens again; over a cab it stays closed.
double openShareBetween(const PointList& points, const CompartmentSpan& span, double from, double to);

// The share of the stretch between `from` and `to` (along, either order) in which something
// inside the compartment shows below the rails (its floor, cargo, the far fence's inner face):
// under a cab's or a van's roof nothing does.
double belowRailsShareBetween(const PointList& points, const CompartmentSpan& span, double from, double to);

// The longest stretch inside the span (metres along) whose width is covered above the rails:
// about 0 for an open compartment, even with cargo standing above the rails here and there; a
// cab's or a van's length where a roof lies inside the box.
double longestClosedStretch(const PointList& points, const CompartmentSpan& span);

// The near side wall (of the two, the one with more points) along a closed stretch, from `from`
// out to `to`, where the rails end: between a headboard and the cab behind it the wall has a
// gap of 0.1-0.3 m (or it ends at the headboard, under a cab narrower than the fences), while a
// fence runs on unbroken past cargo. `bottom` is the compartment's bottom: the wall is looked
// at between it and the rails.
struct NearWall {
    bool seen = false;               // densely enough to tell a break from its scan lines' gaps
    std::optional<double> breakAt;   // along, the break's inner edge (towards `from`)
};
NearWall nearWallAlong(const PointList& points, const CompartmentSpan& span, double bottom, double from, double to);

// How far the near side wall runs on unbroken past `end` (along, walking `outward`), up to
// `reach`; 0 where it is not seen past it.
double nearWallPast(const PointList& points, const CompartmentSpan& span, double bottom, double end, double outward,
                    double reach);

}  // namespace wltcl::core
