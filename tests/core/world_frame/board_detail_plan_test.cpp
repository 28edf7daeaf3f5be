#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/simulation/site_survey.h"
#include "wltcl/core/world_frame/board_detail_plan.h"

namespace wltcl::core {
namespace {

// The platform angle whose scan plane holds p, for a LiDAR mounted on the axis.
double platformAngleOf(const Eigen::Vector3d& p) {
    return std::fmod(-std::atan2(p.z(), p.x()) * 180.0 / M_PI + 360.0, 180.0);
}

bool inAWindow(double angle, const std::vector<PlatformWindow>& windows) {
    for (const auto& window : windows)
        if (angle >= window.startDegrees && angle <= window.endDegrees) return true;
    return false;
}

TEST(BoardDetailPlanTest, TheWindowsHoldEveryBoardPointAndLittleElse) {
    for (std::uint64_t seed = 621; seed < 626; ++seed) {
        const SiteSurvey survey = makeSiteSurvey(seed);
        std::vector<Eigen::AlignedBox3d> boxes;
        for (const auto& box : survey.boxes) boxes.emplace_back(box.low, box.high);
        const auto windows = boardDetailWindows(boxes, LidarMounting{});
        double span = 0.0;
        for (const auto& window : windows) span += window.span();
        EXPECT_LT(span, 120.0) << "site " << seed;
        for (std::size_t i = 0; i < 4; ++i)
            for (const auto& p : survey.cloud)
                if (p.intensity >= 150.0f && survey.boxes[i].contains(p.getVector3fMap().cast<double>())) {
                    ASSERT_TRUE(inAWindow(platformAngleOf(p.getVector3fMap().cast<double>()), windows))
                        << "site " << seed << " P" << i + 1 << " point at " << platformAngleOf(p.getVector3fMap().cast<double>());
                }
    }
}

TEST(BoardDetailPlanTest, ABoxAcrossTheStartOfTheTurnIsSweptAtBothEnds) {
    // A board straight along +x of the platform: its plane is the one at 0 and at 180 deg.
    const Eigen::AlignedBox3d box(Eigen::Vector3d(7.5, -3.8, -0.5), Eigen::Vector3d(8.5, -2.8, 0.5));
    const auto windows = boardDetailWindows({box}, LidarMounting{});
    ASSERT_EQ(windows.size(), 2u);
    EXPECT_DOUBLE_EQ(windows[0].startDegrees, 0.0);
    EXPECT_DOUBLE_EQ(windows[1].endDegrees, 180.0);
    EXPECT_LT(windows[0].span() + windows[1].span(), 10.0);
}

TEST(BoardDetailPlanTest, ABoxAroundTheScannerIsRefused) {
    const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
    EXPECT_THROW(boardDetailWindows({box}, LidarMounting{}), InputError);
}

}  // namespace
}  // namespace wltcl::core

namespace wltcl::core {
namespace {

// The site of a bay as the simulation lays it out, with the scanner at `scanner` (world frame,
// 3.3 m up) and its platform angle 0 along `headingDegrees`.
Site siteSeenFrom(const Eigen::Vector3d& scanner, double headingDegrees) {
    ScannerSettings settings;
    settings.position = scanner;
    Site site;
    site.worldFromPlatform = platformFromWorldOf(settings, headingDegrees).inverse();
    site.parkingArea = {16.0, 4.5, 0.3, 4.0};
    return site;
}

TEST(ParkingAreaWindowTest, TheSweepCoversTheParkingAreaAndNoMore) {
    const Site site = siteSeenFrom({8.0, 6.0, 3.3}, 0.0);
    const PlatformWindow window = parkingAreaWindow(site, LidarMounting{});
    EXPECT_LT(window.span(), 175.0);
    const Eigen::Isometry3d platformFromWorld = site.worldFromPlatform.inverse();
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> x(0.0, 16.0), y(0.0, 4.5), z(0.3, 4.0);
    for (int i = 0; i < 2000; ++i) {
        const double angle = platformAngleOf(platformFromWorld * Eigen::Vector3d(x(random), y(random), z(random)));
        ASSERT_GE(angle, window.startDegrees);
        ASSERT_LE(angle, window.endDegrees);
    }
}

TEST(ParkingAreaWindowTest, AScannerOverTheAreaSweepsTheHalfTurn) {
    const PlatformWindow window = parkingAreaWindow(siteSeenFrom({8.0, 2.0, 3.3}, 0.0), LidarMounting{});
    EXPECT_DOUBLE_EQ(window.startDegrees, 0.0);
    EXPECT_DOUBLE_EQ(window.endDegrees, 180.0);
}

}  // namespace
}  // namespace wltcl::core
