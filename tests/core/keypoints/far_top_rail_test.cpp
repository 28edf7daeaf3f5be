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
// top slat (cargo hides the rest).
PointList slattedTruck(double side) {
    PointList points;
    addWall(points, 0.0, kLength, 0.0, 1.2, kRail);
    const double direction = side > 0 ? 1.0 : -1.0;
    for (const auto& [from, to] : {std::pair{0.0, 2.0}, std::pair{3.5, kLength}}) {
        addWall(points, from, to, side, 1.70, 1.78);
        addWall(points, from, to, side, 1.90, 1.98);
    }
    addWall(points, 0.0, kLength, side, kRail - 0.08, kRail);
    addLevel(points, 0.0, kLength, direction * 0.1, side - direction * 0.1, 1.2);  // floor, below the window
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
    PointList points = slattedTruck(kWidth);
    addLevel(points, 0.0, kLength, 0.0, kWidth, kRail);
    EXPECT_FALSE(search(points));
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
