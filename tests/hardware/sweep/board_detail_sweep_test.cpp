// The board detail sweep of the site step on the real wire protocols: the simulated PLC turns the
// platform across the boards' windows only, the simulated Lakibeam is switched to 10 Hz over its
// HTTP API and back, and the accumulated cloud carries the boards.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "wltcl/core/world_frame/reflector_fit.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/hardware/sweep/board_detail_sweep.h"

namespace wltcl::hardware {
namespace {

class BoardDetailSweepTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(receiver_.start(QHostAddress::LocalHost, 0)) << receiver_.errorString().toStdString();
        receiver_.setSensorAddress(QHostAddress::LocalHost);
        SimulatedDevices::Settings settings;
        settings.seed = 1;       // its pallet and people leave all four boards in sight
        settings.truck.reset();  // the bay cleared for commissioning
        settings.lidarPort = receiver_.boundPort();
        ASSERT_TRUE(devices_.start(settings)) << devices_.error();
        PlcClient::Settings client;
        client.port = devices_.plcPort();
        plc_ = std::make_unique<PlcClient>(client);
        ASSERT_TRUE(plc_->connect()) << plc_->lastError().message;
        for (const auto& centre : devices_.bay().scene.reflectorCentres) {
            const Eigen::Vector3d board = devices_.bay().platformFromWorld * centre;
            trueCentres_.push_back(board);
            boxes_.emplace_back(board - Eigen::Vector3d::Constant(0.5), board + Eigen::Vector3d::Constant(0.5));
        }
    }

    LakibeamConfigClient::Settings lidarHttp(quint16 port) const {
        LakibeamConfigClient::Settings http;
        http.base = QUrl(QStringLiteral("http://127.0.0.1:%1").arg(port));
        http.timeout = std::chrono::milliseconds(500);
        return http;
    }

    LakibeamReceiver receiver_;
    SimulatedDevices devices_;
    std::unique_ptr<PlcClient> plc_;
    std::vector<Eigen::Vector3d> trueCentres_;
    std::vector<Eigen::AlignedBox3d> boxes_;
};

TEST_F(BoardDetailSweepTest, SweepsOnlyTheBoardsWindowsAtTenHertzAndPutsTheSensorBack) {
    LakibeamConfigClient configuration(lidarHttp(devices_.lidarHttpPort()));
    BoardDetailSettings settings;
    settings.stepDegrees = 0.2;  // 2 deg/s: quicker than the product's 1 deg/s, the same path
    core::NullProgress progress;
    const BoardDetailOutcome outcome = sweepBoardsInDetail(*plc_, receiver_, &configuration, boxes_, settings, progress);
    ASSERT_TRUE(outcome.completed) << outcome.reason;
    EXPECT_EQ(outcome.windowsSwept, outcome.windows.size());
    double swept = 0.0;
    for (const auto& window : outcome.windows) swept += window.span();
    EXPECT_LT(swept, 90.0);  // four boards, not the half turn

    // Every point lies in a window's scan planes: nothing else was swept.
    std::size_t outside = 0;
    for (const auto& p : outcome.cloud) {
        const double phi = std::fmod(-std::atan2(double(p.z), double(p.x)) * 180.0 / M_PI + 360.0, 180.0);
        bool inside = false;
        for (const auto& window : outcome.windows)
            inside = inside || (phi >= window.startDegrees - 1.0 && phi <= window.endDegrees + 1.0);
        outside += !inside;
    }
    EXPECT_LT(outside, outcome.cloud.size() / 200);
    for (std::size_t i = 0; i < 4; ++i) {
        core::ReflectorFitSettings fit;
        fit.nominalRadius = devices_.bay().yard.reflectorRadius;
        const core::ReflectorFit board = core::fitReflector(
            outcome.cloud, core::SelectionRegion::box(boxes_[i].min(), boxes_[i].max()), fit, "P" + std::to_string(i + 1));
        // On a loaded machine the emulator keeps fewer lines; the fit's own sigma then says so.
        EXPECT_GE(board.pointCount, 30u) << "P" << i + 1;
        EXPECT_LT((board.centre - trueCentres_[i]).norm(), std::max(0.01, 3.0 * board.uncertainty))
            << "P" << i + 1 << " from " << board.pointCount << " points, sigma " << board.uncertainty;
    }
    const auto overview = configuration.overview();
    ASSERT_TRUE(overview.has_value());
    EXPECT_EQ(overview->scanFrequencyHz, 25);  // as it was before the detail sweep
}

TEST_F(BoardDetailSweepTest, AnUnreachableLidarConfigurationStopsItBeforeThePlatformMoves) {
    LakibeamConfigClient configuration(lidarHttp(1));  // nothing listens on port 1
    core::NullProgress progress;
    const BoardDetailOutcome outcome = sweepBoardsInDetail(*plc_, receiver_, &configuration, boxes_, {}, progress);
    EXPECT_FALSE(outcome.completed);
    EXPECT_NE(outcome.reason.find("cannot read the LiDAR's configuration"), std::string::npos) << outcome.reason;
    EXPECT_EQ(outcome.windowsSwept, 0u);
    EXPECT_TRUE(outcome.cloud.empty());
}

}  // namespace
}  // namespace wltcl::hardware
