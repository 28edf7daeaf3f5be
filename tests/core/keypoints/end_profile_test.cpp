// The closed-end profile: where a compartment's open top closes, seen from above.
#include <gtest/gtest.h>

#include "point_patches.h"
#include "wltcl/core/keypoints/end_profile.h"

namespace wltcl::core {
namespace {

using test::addLevel;
using test::addWall;

constexpr double kLength = 6.0, kWidth = 2.2, kTop = 2.2;

// A compartment from x = 0 to kLength between y = 0 and kWidth, rails at kTop: its floor, its
// two rails running from x0 to x1.
PointList compartment(double railsFrom, double railsTo) {
    PointList points;
    addLevel(points, 0.0, kLength, 0.1, kWidth - 0.1, 1.2);
    addLevel(points, railsFrom, railsTo, 0.0, 0.04, kTop);
    addLevel(points, railsFrom, railsTo, kWidth - 0.04, kWidth, kTop);
    return points;
}

CompartmentSpan spanOf(double front, double bothRailsFront) {
    CompartmentSpan span;
    span.forward = Eigen::Vector3d::UnitX();
    span.left = Eigen::Vector3d::UnitY();
    span.rear = 0.0;
    span.front = front;
    span.right = 0.0;
    span.left_ = kWidth;
    span.top = kTop;
    span.bothRailsFront = bothRailsFront;
    span.bothRailsRear = 0.0;
    return span;
}

TEST(EndProfileTest, ACabAsHighAndWideAsTheFencesEndsTheCompartmentWhereItsRoofStarts) {
    // The rails run on 2 m along the cab's side walls, so their extent alone is 2 m too long.
    PointList points = compartment(0.0, kLength + 2.0);
    addLevel(points, kLength + 0.05, kLength + 2.0, 0.0, kWidth, kTop);  // the cab roof
    const ClosedEnds ends = findClosedEnds(points, spanOf(kLength + 2.0, kLength - 3.0));
    ASSERT_TRUE(ends.front.has_value());
    EXPECT_NEAR(*ends.front, kLength, 0.1);
    EXPECT_TRUE(ends.middleOpen);
}

TEST(EndProfileTest, CargoStandingAboveTheFencesWithBothRailsRunningOnIsNotAnEnd) {
    PointList points = compartment(0.0, kLength);
    addLevel(points, 4.0, 5.0, 0.2, kWidth - 0.2, kTop + 0.2);  // a crate over the rails
    const ClosedEnds ends = findClosedEnds(points, spanOf(kLength, kLength));
    EXPECT_FALSE(ends.front.has_value()) << "front at " << ends.front.value_or(0.0);
}

TEST(EndProfileTest, AClosedStretchRunningToTheRailsEndIsUnresolvedNotCargo) {
    // Both rails run on 2 m along the sides of a cab as high as the fences: the closing stretch
    // is taken for cargo, but the top never opens again before the rails end.
    // The rails' common end lies a little past the roof's last points (the cab's front face).
    PointList points = compartment(0.0, kLength + 2.0);
    addLevel(points, kLength + 0.05, kLength + 2.0, 0.0, kWidth, kTop);
    const ClosedEnds ends = findClosedEnds(points, spanOf(kLength + 2.0, kLength + 2.25));
    EXPECT_FALSE(ends.front.has_value());
    ASSERT_TRUE(ends.frontUnresolved.has_value());
    EXPECT_NEAR(*ends.frontUnresolved, kLength, 0.1);

    // A crate with open top beyond it is cargo and nothing else.
    PointList cargo = compartment(0.0, kLength);
    addLevel(cargo, 4.0, 5.0, 0.1, kWidth - 0.1, kTop + 0.2);
    const ClosedEnds open = findClosedEnds(cargo, spanOf(kLength, kLength));
    EXPECT_FALSE(open.frontUnresolved.has_value());
}

// The near side wall (y = 0, seen with more points than the far one) between the floor (1.2 m)
// and the rails, sampled every 4 cm along.
TEST(EndProfileTest, TheNearWallBreaksAtACabsGapAndRunsOnPastCargo) {
    const CompartmentSpan span = spanOf(kLength + 2.0, kLength + 2.0);
    PointList fenceThenCab;
    addWall(fenceThenCab, 0.0, kLength, 0.0, 1.3, kTop - 0.12);                // the fence
    addWall(fenceThenCab, kLength + 0.2, kLength + 2.0, 0.0, 1.3, kTop - 0.12);  // the cab, 0.2 m on
    const NearWall cab = nearWallAlong(fenceThenCab, span, 1.2, kLength - 1.0, kLength + 2.0);
    ASSERT_TRUE(cab.seen);
    ASSERT_TRUE(cab.breakAt.has_value());
    EXPECT_NEAR(*cab.breakAt, kLength, 0.05);

    PointList fence;
    addWall(fence, 0.0, kLength + 2.0, 0.0, 1.3, kTop - 0.12);
    const NearWall cargo = nearWallAlong(fence, span, 1.2, kLength - 1.0, kLength + 2.0);
    EXPECT_TRUE(cargo.seen);
    EXPECT_FALSE(cargo.breakAt.has_value()) << "break at " << cargo.breakAt.value_or(0.0);
    // Walking out to the rear works the same way, the break's inner edge towards `from`.
    const NearWall rear = nearWallAlong(fenceThenCab, span, 1.2, kLength + 2.0, kLength - 1.0);
    ASSERT_TRUE(rear.breakAt.has_value());
    EXPECT_NEAR(*rear.breakAt, kLength + 0.2, 0.05);
}

TEST(EndProfileTest, HowFarTheNearWallRunsOnPastAnEnd) {
    PointList points;
    addWall(points, 0.0, kLength + 0.9, 0.0, 1.3, kTop - 0.12);
    const CompartmentSpan span = spanOf(kLength, kLength);
    EXPECT_NEAR(nearWallPast(points, span, 1.2, kLength, 1.0, 2.0), 0.9, 0.05);
    EXPECT_NEAR(nearWallPast(points, span, 1.2, 0.0, -1.0, 2.0), 0.0, 1e-9);  // nothing behind x = 0
    PointList few;
    addWall(few, kLength, kLength + 0.1, 0.0, 1.3, 1.4);  // a post, not a wall
    EXPECT_EQ(nearWallPast(few, span, 1.2, kLength, 1.0, 2.0), 0.0);
}

TEST(EndProfileTest, AnOpenTopWithNothingAcrossItHasNoClosedEnd) {
    const ClosedEnds ends = findClosedEnds(compartment(0.0, kLength), spanOf(kLength, kLength));
    EXPECT_FALSE(ends.front.has_value());
    EXPECT_FALSE(ends.rear.has_value());
}

TEST(EndProfileTest, ARoofOverTheWholeBoxIsACoveredStretchAndNotAnOpenCompartment) {
    PointList points = compartment(0.0, kLength);
    addLevel(points, 0.0, kLength, 0.0, kWidth, kTop + 0.05);
    EXPECT_GT(longestClosedStretch(points, spanOf(kLength, kLength)), 5.0);
    EXPECT_FALSE(findClosedEnds(points, spanOf(kLength, kLength)).middleOpen);
    // Cargo above the rails here and there leaves gaps across the width.
    PointList cargo = compartment(0.0, kLength);
    addLevel(cargo, 2.0, 3.0, 0.3, 1.2, kTop + 0.2);
    EXPECT_LT(longestClosedStretch(cargo, spanOf(kLength, kLength)), 0.5);
}

}  // namespace
}  // namespace wltcl::core
