// One scan on the real wire protocols: the simulated PLC (Modbus TCP) turns the platform, the
// simulated Lakibeam (MSOP over UDP) ray-casts the bay at the angle it reads from the PLC, and the
// orchestrator assembles the cloud while the sweep runs.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QUdpSocket>

#include <atomic>
#include <mutex>
#include <thread>

#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/world_frame/parking_area.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/hardware/sweep/sweep_orchestrator.h"

namespace wltcl::hardware {
namespace {

// Calls `action` once the progress passes `fraction` (a sweep share of the bar).
class ActAt final : public core::Progress {
public:
    ActAt(double fraction, std::function<void()> action) : fraction_(fraction), action_(std::move(action)) {}
    void report(double fraction, std::string_view) override {
        if (fraction > fraction_ && !done_.exchange(true)) action_();
    }
    bool cancelRequested() const override { return cancel_; }
    std::atomic<bool> cancel_{false};

private:
    double fraction_;
    std::function<void()> action_;
    std::atomic<bool> done_{false};
};

class SweepOrchestratorTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(receiver_.start(QHostAddress::LocalHost, 0)) << receiver_.errorString().toStdString();
        SimulatedDevices::Settings settings;
        settings.seed = 7;
        settings.lidarPort = receiver_.boundPort();
        settings.lidar.clockStartUs = 0xFFFFFFFFull - 2'000'000;  // the u32 stamp wraps during the test
        ASSERT_TRUE(devices_.start(settings)) << devices_.error();
        PlcClient::Settings client;
        client.port = devices_.plcPort();
        plc_ = std::make_unique<PlcClient>(client);
        ASSERT_TRUE(plc_->connect()) << plc_->lastError().message;
    }

    ScanOutcome scan(core::Progress& progress, ScanSettings settings = quickScan()) {
        SweepOrchestrator orchestrator(receiver_, settings, [this](SweepState state, const std::string& detail) {
            std::lock_guard<std::mutex> lock(mutex_);
            states_.push_back(state);
            details_.push_back(detail);
        });
        return orchestrator.run(*plc_, progress);
    }

    // A half turn at 30 deg/s: 1.2 deg between scan lines, six seconds.
    static ScanSettings quickScan() {
        ScanSettings settings;
        settings.plan.startMdeg = 0;
        settings.plan.endMdeg = 180'000;
        settings.plan.speedMdps = 30'000;
        settings.plan.accelerationMdps2 = 120'000;
        return settings;
    }

    bool platformStopped() {
        for (int i = 0; i < 100; ++i) {
            const auto status = plc_->poll();
            if (status && !status->has(plc::kSweepActive) && !status->has(plc::kMoving)) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return false;
    }

    LakibeamReceiver receiver_;
    SimulatedDevices devices_;
    std::unique_ptr<PlcClient> plc_;
    std::mutex mutex_;
    std::vector<SweepState> states_;
    std::vector<std::string> details_;
};

// A platform found moving when a scan starts is stopped first; when the PLC takes no command (its
// command block refused, so neither the heartbeat nor STOP), the scan is a fault that says the
// platform state is unknown, never a sweep from a moving start.
TEST_F(SweepOrchestratorTest, AMovingPlatformThatTakesNoCommandsIsAFaultWithItsStateUnknown) {
    ASSERT_TRUE(plc_->send(plc::Command::Enable));
    ASSERT_TRUE(plc_->send(plc::Command::Home));
    bool moving = false;
    for (int i = 0; i < 100 && !moving; ++i) {
        const auto status = plc_->poll();
        moving = status && status->has(plc::kMoving);
        if (!moving) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_TRUE(moving) << "homing did not start";
    devices_.plc().refuseCommandWrites(true);
    core::NullProgress progress;
    const ScanOutcome outcome = scan(progress);
    devices_.plc().refuseCommandWrites(false);
    EXPECT_EQ(outcome.state, SweepState::Fault);
    EXPECT_NE(outcome.reason.find("the platform state is unknown"), std::string::npos) << outcome.reason;
}

TEST_F(SweepOrchestratorTest, AFullScanHomesSweepsAndLocatesTheParkedTruck) {
    core::NullProgress progress;
    const ScanOutcome outcome = scan(progress);
    ASSERT_EQ(outcome.state, SweepState::Done) << outcome.reason;
    EXPECT_EQ(states_, (std::vector<SweepState>{SweepState::Homing, SweepState::Sweeping, SweepState::Assembling, SweepState::Done}));
    EXPECT_GT(outcome.cloud.size(), 50'000u);
    EXPECT_EQ(outcome.lidar.malformed, 0u);
    EXPECT_EQ(outcome.lidar.lostPackets, 0u);
    EXPECT_GE(outcome.sweepId, 1u);
    EXPECT_GT(outcome.linesKept, 100u);
    EXPECT_FALSE(outcome.platformUnsteady) << outcome.linesOffSpeed << " lines off speed, " << outcome.linesKept << " kept";

    // The cloud is the bay: in the world frame the truck sits where it was parked.
    const core::LoadingBay& bay = devices_.bay();
    const core::Cloud vehicle = core::cropToParkingArea(
        outcome.cloud, bay.platformFromWorld.inverse(),
        {bay.yard.parkingLength, bay.yard.parkingWidth, bay.yard.cropLowest, bay.yard.cropHighest});
    const core::LocatorResult result = core::CompartmentLocator().locate(vehicle);
    ASSERT_TRUE(result.located()) << result.reason;
    const auto& truth = bay.scene.truth;
    const core::AddScore score =
        core::scoreKeyPoints(result.keyPoints, truth.keyPoints, truth.forward, truth.length, truth.width, truth.height);
    EXPECT_TRUE(score.correctAt(0.05)) << "ADD " << score.add << " m of " << score.size;
    RecordProperty("add_mm", static_cast<int>(score.add * 1000));
    RecordProperty("last_line_to_cloud_ms", static_cast<int>(outcome.lastLineToCloudMs));
}

TEST_F(SweepOrchestratorTest, ADriveThatCannotHoldItsSpeedIsReportedAsTurningUnsteadily) {
    devices_.plc().setSpeedRipple(0.15);
    core::NullProgress progress;
    const ScanOutcome outcome = scan(progress);
    ASSERT_EQ(outcome.state, SweepState::Done) << outcome.reason;
    EXPECT_TRUE(outcome.platformUnsteady) << outcome.linesOffSpeed << " lines off speed, " << outcome.linesKept << " kept";
    EXPECT_GT(outcome.linesOffSpeed, 40u);
}

TEST(PlatformSteadinessTest, OnlyLinesBeyondTheTwoRampsCount) {
    SweepPlan quick;
    quick.speedMdps = 30'000;
    quick.accelerationMdps2 = 120'000;
    EXPECT_FALSE(platformTurnedUnsteadily(quick, 144, 12));  // what a good quick sweep gives
    EXPECT_TRUE(platformTurnedUnsteadily(quick, 144, 60));
    const SweepPlan paper;  // 7.5 deg/s
    EXPECT_FALSE(platformTurnedUnsteadily(paper, 593, 13));
    EXPECT_TRUE(platformTurnedUnsteadily(paper, 593, 100));
}

TEST_F(SweepOrchestratorTest, ALidarThatFallsSilentMidSweepStopsThePlatform) {
    ActAt progress(0.4, [this] { devices_.lidar().setSilent(true); });
    const ScanOutcome outcome = scan(progress);
    EXPECT_EQ(outcome.state, SweepState::Fault);
    EXPECT_NE(outcome.reason.find("no LiDAR data for 500 ms"), std::string::npos) << outcome.reason;
    EXPECT_TRUE(outcome.cloud.empty());  // a partial sweep is never handed on
    EXPECT_TRUE(platformStopped());
    ASSERT_FALSE(states_.empty());
    EXPECT_EQ(states_.back(), SweepState::Fault);
}

TEST_F(SweepOrchestratorTest, AnEmergencyStopDuringTheSweepIsAFault) {
    ActAt progress(0.4, [this] { devices_.plc().setEmergencyStop(true); });
    const ScanOutcome outcome = scan(progress);
    EXPECT_EQ(outcome.state, SweepState::Fault);
    EXPECT_NE(outcome.reason.find("emergency stop"), std::string::npos) << outcome.reason;
    EXPECT_TRUE(outcome.cloud.empty());
}

TEST_F(SweepOrchestratorTest, CancelEndsInCancelledWithThePlatformStopped) {
    ActAt progress(0.3, [] {});
    std::thread canceller([&] {
        while (!progress.cancel_) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            if (receiver_.statistics().packets > 200) progress.cancel_ = true;  // a second into the scan
        }
    });
    const ScanOutcome outcome = scan(progress);
    canceller.join();
    EXPECT_EQ(outcome.state, SweepState::Cancelled) << outcome.reason;
    EXPECT_TRUE(platformStopped());
}

TEST_F(SweepOrchestratorTest, APlcThatGoesAwayMidSweepIsReportedLost) {
    ActAt progress(0.4, [this] { devices_.plc().setReplyDelay(std::chrono::milliseconds(2000)); });
    const ScanOutcome outcome = scan(progress);
    EXPECT_EQ(outcome.state, SweepState::Fault);
    EXPECT_EQ(outcome.reason.rfind("PLC lost", 0), 0u) << outcome.reason;
    EXPECT_TRUE(outcome.cloud.empty());
}

TEST_F(SweepOrchestratorTest, APlcThatComesBackServesTheNextScan) {
    ActAt progress(0.4, [this] { devices_.plc().dropConnection(); });
    const ScanOutcome lost = scan(progress);
    EXPECT_EQ(lost.state, SweepState::Fault);
    EXPECT_EQ(lost.reason.rfind("PLC lost", 0), 0u) << lost.reason;
    // The link comes back; the PLC stopped on its heartbeat watchdog and latched the loss.
    ASSERT_TRUE(plc_->connect()) << plc_->lastError().message;
    ASSERT_TRUE(plc_->send(plc::Command::ResetFault)) << plc_->lastError().message;
    core::NullProgress calm;
    const ScanOutcome next = scan(calm);
    EXPECT_EQ(next.state, SweepState::Done) << next.reason;
    EXPECT_GT(next.cloud.size(), 50'000u);
}

TEST_F(SweepOrchestratorTest, ModbusExceptionRepliesEndTheScanAsAFaultThatSaysSo) {
    devices_.plc().refuseCommandWrites(true);
    core::NullProgress progress;
    const ScanOutcome outcome = scan(progress);
    EXPECT_EQ(outcome.state, SweepState::Fault);
    EXPECT_EQ(outcome.reason.rfind("PLC configuration fault", 0), 0u) << outcome.reason;
    EXPECT_NE(outcome.reason.find("Illegal data address"), std::string::npos) << outcome.reason;
    EXPECT_TRUE(outcome.cloud.empty());
}

TEST_F(SweepOrchestratorTest, MalformedPacketsAtAHighRateAreCountedAndTheScanStillSucceeds) {
    std::atomic<bool> flooding{true};
    std::thread flood([&] {
        QUdpSocket attacker;
        const QByteArray junk(1206, '\x11');
        while (flooding) {
            for (int i = 0; i < 20; ++i) attacker.writeDatagram(junk, QHostAddress::LocalHost, receiver_.boundPort());
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    });
    core::NullProgress progress;
    const ScanOutcome outcome = scan(progress);
    flooding = false;
    flood.join();
    ASSERT_EQ(outcome.state, SweepState::Done) << outcome.reason;
    EXPECT_GT(outcome.lidar.malformed, 1000u);  // about 10 000 junk datagrams a second
    EXPECT_GT(outcome.cloud.size(), 50'000u);
}

}  // namespace
}  // namespace wltcl::hardware
