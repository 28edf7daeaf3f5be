// The vehicle's pitch from its lines, checked by its top rails.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "wltcl/core/keypoints/vehicle_levelling.h"

namespace wltcl::core {
namespace {

constexpr double kLength = 8.0, kRailHeight = 2.6;

// A fence's top rail along x at side y, rising by `slopeDegrees`, seen as its top and, as rays at
// grazing incidence see it, a strip of its inner face below the top that grows toward x = 0.
void addRail(PointList& points, double y, double slopeDegrees) {
    const double rise = std::tan(slopeDegrees * M_PI / 180.0);
    for (double x = 0.0; x <= kLength; x += 0.05) {
        const double top = kRailHeight + rise * x;
        points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(top));
        for (double below = 0.03; below < 0.12 * (1.0 - x / kLength); below += 0.03)
            points.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(top - below));
    }
}

KeyPoints boxOverRails(double leftY, double rightY) {
    KeyPoints corners{};
    // 4 front-left-top, 5 front-right-top, 6 rear-right-top, 7 rear-left-top; front at x = kLength.
    corners[4] = {kLength, leftY, kRailHeight};
    corners[5] = {kLength, rightY, kRailHeight};
    corners[6] = {0.0, rightY, kRailHeight};
    corners[7] = {0.0, leftY, kRailHeight};
    return corners;
}

TEST(VehicleLevellingTest, TheTopRailsSlopeIsReadFromTheirHighestPoints) {
    PointList points;
    addRail(points, 0.0, 1.2);
    const auto slope = railSlopeDegrees(points, {0.0, 0.0, kRailHeight}, {kLength, 0.0, kRailHeight});
    ASSERT_TRUE(slope.has_value());
    EXPECT_NEAR(*slope, 1.2, 0.05);
    // Read from the front to the rear the slope changes sign.
    EXPECT_NEAR(*railSlopeDegrees(points, {kLength, 0.0, kRailHeight}, {0.0, 0.0, kRailHeight}), -1.2, 0.05);
}

TEST(VehicleLevellingTest, CargoAboveARailStretchDoesNotMoveItsSlope) {
    PointList points;
    addRail(points, 0.0, 0.0);
    for (double x = 3.0; x <= 4.0; x += 0.05)  // a crate's top 0.2 m over the rail, inside its band
        points.emplace_back(static_cast<float>(x), 0.0f, static_cast<float>(kRailHeight + 0.2));
    EXPECT_NEAR(*railSlopeDegrees(points, {0.0, 0.0, kRailHeight}, {kLength, 0.0, kRailHeight}), 0.0, 0.05);
}

TEST(VehicleLevellingTest, ARailSeenOverLessThanMostOfItsLengthTellsNoSlope) {
    PointList points;
    addRail(points, 0.0, 1.0);
    PointList firstThird;
    for (const auto& p : points)
        if (p.x() < kLength / 3.0) firstThird.push_back(p);
    EXPECT_FALSE(railSlopeDegrees(firstThird, {0.0, 0.0, kRailHeight}, {kLength, 0.0, kRailHeight}).has_value());
}

TEST(VehicleLevellingTest, ADegenerateRailIsNotRead) {
    PointList points;
    addRail(points, 0.0, 1.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(railSlopeDegrees(points, {0.0, 0.0, kRailHeight}, {nan, 0.0, kRailHeight}).has_value());
    EXPECT_FALSE(railSlopeDegrees(points, {1.0, 0.0, kRailHeight}, {1.0, 0.0, kRailHeight}).has_value());
    EXPECT_FALSE(railSlopeDegrees(points, {0.0, 0.0, kRailHeight}, {1e9, 0.0, kRailHeight}).has_value());
}

TEST(VehicleLevellingTest, BothRailsGiveTheSlopeAlongTheHeadingOnlyWhenTheyAgree) {
    PointList points;
    addRail(points, 0.0, 0.8);
    addRail(points, -2.4, 0.8);
    const KeyPoints box = boxOverRails(0.0, -2.4);
    EXPECT_NEAR(*railsSlopeDegrees(points, box, Eigen::Vector2d::UnitX()), 0.8, 0.05);
    EXPECT_NEAR(*railsSlopeDegrees(points, box, -Eigen::Vector2d::UnitX()), -0.8, 0.05);

    PointList disagreeing;
    addRail(disagreeing, 0.0, 0.8);
    addRail(disagreeing, -2.4, -0.2);
    EXPECT_FALSE(railsSlopeDegrees(disagreeing, box, Eigen::Vector2d::UnitX()).has_value());
}

TEST(VehicleLevellingTest, APitchLevelsTheLinesAlongItsHeading) {
    const Eigen::Vector3d pivot(4.0, 0.0, 1.5);
    const VehicleLevelling levelling = levellingByPitch(Eigen::Vector2d::UnitX(), 1.5, pivot);
    ASSERT_TRUE(levelling.applied);
    const double rise = std::tan(1.5 * M_PI / 180.0);
    const Eigen::Vector3d rear = levelling.levelFromWorld * Eigen::Vector3d(0.0, 0.0, 1.5 - 4.0 * rise);
    const Eigen::Vector3d front = levelling.levelFromWorld * Eigen::Vector3d(8.0, 0.0, 1.5 + 4.0 * rise);
    EXPECT_NEAR(front.z() - rear.z(), 0.0, 1e-9);
}

}  // namespace
}  // namespace wltcl::core
