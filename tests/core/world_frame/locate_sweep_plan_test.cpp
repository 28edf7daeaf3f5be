// The Locate truck sweep planned from the site: the window and the speed from the line spacing.
#include <gtest/gtest.h>

#include <cmath>

#include "wltcl/core/simulation/truck_scene.h"
#include "wltcl/core/world_frame/locate_sweep_plan.h"

namespace wltcl::core {
namespace {

// A 16 x 4.5 m parking area with the scanner at `scanner` (world frame).
Site siteSeenFrom(const Eigen::Vector3d& scanner) {
    ScannerSettings settings;
    settings.position = scanner;
    Site site;
    site.worldFromPlatform = platformFromWorldOf(settings, 0.0).inverse();
    site.parkingArea = {16.0, 4.5, 0.3, 4.0};
    return site;
}

TEST(LocateSweepPlanTest, TheSpeedKeepsTheLineSpacingAtTheFarCorner) {
    const Site site = siteSeenFrom({8.0, 6.0, 3.3});
    const LocateSweepPlan plan = planLocateSweep(site, LidarMounting{}, SweepDensity::fine());
    // The far corners are 8 m along and 6 m across from the scanner: 10 m.
    EXPECT_NEAR(plan.farthestMetres, 10.0, 1e-6);
    EXPECT_NEAR(plan.lineSpacingMetres, 0.06, 1e-9);
    EXPECT_NEAR(plan.lineStepDegrees, 0.06 / 10.0 * 180.0 / M_PI, 1e-9);
    EXPECT_NEAR(plan.speedDegreesPerSecond, plan.lineStepDegrees * 25.0, 1e-9);
    EXPECT_NEAR(plan.seconds, plan.window.span() / plan.speedDegreesPerSecond +
                                  2.0 * plan.speedDegreesPerSecond / plan.accelerationDegreesPerSecond2,
                1e-9);
    EXPECT_NE(plan.summary().find("6 cm between lines 10.0 m away"), std::string::npos) << plan.summary();
}

TEST(LocateSweepPlanTest, AFartherScannerSweepsSlowerAndFastIsQuickerThanFine) {
    const LocateSweepPlan near = planLocateSweep(siteSeenFrom({8.0, 6.0, 3.3}), LidarMounting{}, SweepDensity::fine());
    const LocateSweepPlan far = planLocateSweep(siteSeenFrom({0.0, 8.5, 3.3}), LidarMounting{}, SweepDensity::fine());
    EXPECT_GT(far.farthestMetres, near.farthestMetres);
    EXPECT_LT(far.speedDegreesPerSecond, near.speedDegreesPerSecond);
    const LocateSweepPlan fast = planLocateSweep(siteSeenFrom({8.0, 6.0, 3.3}), LidarMounting{}, SweepDensity::fast());
    EXPECT_GT(fast.speedDegreesPerSecond, near.speedDegreesPerSecond);
    EXPECT_LT(fast.seconds, near.seconds);
}

TEST(LocateSweepPlanTest, TheSpeedStaysWithinThePlatformsLimits) {
    SweepDensity coarse;
    coarse.lineSpacingMetres = 5.0;
    EXPECT_DOUBLE_EQ(planLocateSweep(siteSeenFrom({8.0, 6.0, 3.3}), LidarMounting{}, coarse).speedDegreesPerSecond,
                     coarse.maximumSpeedDegreesPerSecond);
}

TEST(LocateSweepPlanTest, AGivenSpeedIsReportedWithTheSpacingItBuys) {
    const LocateSweepPlan plan = planLocateSweepAt(siteSeenFrom({8.0, 6.0, 3.3}), LidarMounting{}, 30.0, SweepDensity{});
    EXPECT_DOUBLE_EQ(plan.speedDegreesPerSecond, 30.0);
    EXPECT_NEAR(plan.lineSpacingMetres, 10.0 * 1.2 * M_PI / 180.0, 1e-9);
}

}  // namespace
}  // namespace wltcl::core
