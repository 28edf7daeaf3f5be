// The far fence's top rail from the points, when only the near one was found as a line.
#include <gtest/gtest.h>

#include "point_patches.h"
#include "wltcl/core/keypoints/far_top_rail.h"

namespace wltcl::core {
namespace {

using test::addLevel;
using test::addWall;

constexpr double kLength = 6.0, kWidth = 2.3, kRail = 2.2;

// The near fence at y = 0 (its rail the line already found), the far fence at y = side, seen
// over the near one: slats at three heights with gaps between, and along one stretch only its
// top slat (cargo hides the rest). The floor shows between them unless something covers it.
enum class Floor { Seen, Hidden };
PointList slattedTruck(double side, Floor floor = Floor::Seen) {
    PointList points;
    addWall(points, 0.0, kLength, 0.0, 1.2, kRail);
    const double direction = side > 0 ? 1.0 : -1.0;
    for (const auto& [from, to] : {std::pair{0.0, 2.0}, std::pair{3.5, kLength}}) {
        addWall(points, from, to, side, 1.70, 1.78);
        addWall(points, from, to, side, 1.90, 1.98);
    }
    addWall(points, 0.0, kLength, side, kRail - 0.08, kRail);
    if (floor == Floor::Seen) addLevel(points, 0.0, kLength, direction * 0.1, side - direction * 0.1, 1.2);
    return points;
}

TopRail nearRail() { return {0.0, kRail, 0.0, kLength, kLength}; }

std::optional<TopRail> search(const PointList& points) {
    return findFarTopRail(points, Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), nearRail(), {});
}

TEST(FarTopRailTest, ASlattedFarFenceGivesItsRailAtItsSideAndHeight) {
    const auto rail = search(slattedTruck(kWidth));
    ASSERT_TRUE(rail);
    EXPECT_NEAR(rail->side, kWidth, 0.05);
    EXPECT_NEAR(rail->height, kRail, 0.03);
    EXPECT_NEAR(rail->first, 0.0, 0.3);
    EXPECT_NEAR(rail->last, kLength, 0.3);
}

TEST(FarTopRailTest, TheFarFenceIsFoundOnEitherSideOfTheNearOne) {
    const auto rail = search(slattedTruck(-kWidth));
    ASSERT_TRUE(rail);
    EXPECT_NEAR(rail->side, -kWidth, 0.05);
}

TEST(FarTopRailTest, ARoofBetweenTheTwoIsAVanNotAnOpenBody) {
    PointList points = slattedTruck(kWidth, Floor::Hidden);  // nothing under a roof is in sight
    addLevel(points, 0.0, kLength, 0.0, kWidth, kRail);
    EXPECT_FALSE(search(points));
}

// Cargo standing over the rails covers most of the top between them, as a roof would, but the
// floor shows through the gaps between the items: the top is open, and the far rail is found.
TEST(FarTopRailTest, CargoStandingOverTheRailsLeavesTheTopOpenBetweenTheItems) {
    PointList points = slattedTruck(kWidth, Floor::Hidden);
    const std::pair<double, double> items[] = {{0.0, 1.1}, {1.5, 2.6}, {3.0, 4.1}, {4.5, 5.6}};
    for (const auto& [from, to] : items) addLevel(points, from, to, 0.25, kWidth - 0.25, kRail + 0.2);
    for (const auto& gap : {std::pair{1.1, 1.5}, std::pair{2.6, 3.0}, std::pair{4.1, 4.5}, std::pair{5.6, kLength}})
        addLevel(points, gap.first, gap.second, 0.1, kWidth - 0.1, 1.2);
    const auto rail = search(points);
    ASSERT_TRUE(rail);
    EXPECT_NEAR(rail->side, kWidth, 0.05);
    EXPECT_NEAR(rail->height, kRail, 0.03);
}

TEST(FarTopRailTest, AWallRisingWellAboveTheNearRailIsNoFence) {
    PointList points;
    addWall(points, 0.0, kLength, 0.0, 1.2, kRail);
    addWall(points, 0.0, kLength, kWidth, 1.0, 3.6);  // a neighbour's van side
    EXPECT_FALSE(search(points));
}

TEST(FarTopRailTest, CargoOfManyHeightsAgainstTheFarSideHasNoCommonTop) {
    PointList points;
    addWall(points, 0.0, kLength, 0.0, 1.2, kRail);
    const double tops[] = {1.75, 2.05, 2.45, 1.85, 2.3, 1.95};
    for (int i = 0; i < 6; ++i) addWall(points, i * 1.0, i * 1.0 + 0.9, kWidth, 1.2, tops[i]);
    EXPECT_FALSE(search(points));
}

TEST(FarTopRailTest, NothingAcrossIsNothingFound) {
    PointList points;
    addWall(points, 0.0, kLength, 0.0, 1.2, kRail);
    EXPECT_FALSE(search(points));
}

}  // namespace
}  // namespace wltcl::core
