// A whole platform sweep, PC client against the simulated S7-1200 over Modbus TCP.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <thread>

#include "wltcl/hardware/plc/platform_sweep.h"
#include "wltcl/hardware/plc/plc_emulator.h"

namespace wltcl::hardware {
namespace {

using namespace plc;

constexpr double kDegree = M_PI / 180.0;

class CancelAfter final : public core::Progress {
public:
    explicit CancelAfter(double fraction) : limit_(fraction) {}
    void report(double fraction, std::string_view) override {
        if (fraction > limit_) cancel_ = true;
    }
    bool cancelRequested() const override { return cancel_; }

private:
    double limit_;
    std::atomic<bool> cancel_{false};
};

class PlatformSweepTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(plc_.start()) << plc_.error();
        PlcClient::Settings settings;
        settings.port = plc_.port();
        client_ = std::make_unique<PlcClient>(settings);
        ASSERT_TRUE(client_->connect()) << client_->lastError().message;
    }
    void enableAndHome() {
        ASSERT_TRUE(client_->send(Command::Enable));
        ASSERT_TRUE(client_->send(Command::Home));
        for (int i = 0; i < 500; ++i) {
            const auto status = client_->poll();
            if (status && status->has(kHomed) && status->has(kInPosition)) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        FAIL() << "homing did not finish";
    }
    // Runs `action` on its own thread once the platform passes `degrees` (or after 10 s).
    std::thread onceAt(double degrees, std::function<void()> action) {
        return std::thread([this, degrees, action = std::move(action)] {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
            while (plc_.angleDegrees() < degrees && std::chrono::steady_clock::now() < deadline)
                std::this_thread::sleep_for(std::chrono::milliseconds(5));
            action();
        });
    }

    static SweepPlan quickPlan() {
        SweepPlan plan;
        plan.startMdeg = 10'000;
        plan.endMdeg = 40'000;
        plan.speedMdps = 30'000;
        plan.accelerationMdps2 = 180'000;
        plan.pollInterval = std::chrono::milliseconds(20);
        return plan;
    }
    PlcEmulator plc_;
    std::unique_ptr<PlcClient> client_;
};

TEST_F(PlatformSweepTest, RecordsTheAnglesOfTheWholeSweepOnThePcClock) {
    enableAndHome();
    double angleAtStart = -1.0;
    int streamed = 0;
    core::NullProgress progress;
    const PlatformSweepResult result = runPlatformSweep(
        *client_, quickPlan(), progress, [&] { angleAtStart = plc_.angleDegrees(); }, [&](const core::AngleSample&) { ++streamed; });
    ASSERT_TRUE(result.completed) << result.error.message;
    EXPECT_NEAR(angleAtStart, 10.0, 0.01) << "the LiDAR capture starts with the platform in position";
    EXPECT_EQ(result.sweepId, 1u);
    ASSERT_GE(result.angles.size(), 30u);  // 1 s at 20 ms polls
    EXPECT_EQ(streamed, static_cast<int>(result.angles.size()));
    for (std::size_t i = 1; i < result.angles.size(); ++i) {
        ASSERT_GT(result.angles[i].timeUs, result.angles[i - 1].timeUs);
        ASSERT_GE(result.angles[i].phi, result.angles[i - 1].phi);
    }
    EXPECT_NEAR(result.angles.front().phi, 10.0 * kDegree, 1e-4);
    EXPECT_NEAR(result.angles.back().phi, 40.0 * kDegree, 1e-4);

    // Cruise speed seen through the clock mapping: 30 deg/s on the PC clock.
    const auto middle = [&](double fraction) { return result.angles[static_cast<std::size_t>(fraction * (result.angles.size() - 1))]; };
    const core::AngleSample a = middle(0.4), b = middle(0.6);
    const double speed = (b.phi - a.phi) / (1e-6 * static_cast<double>(b.timeUs - a.timeUs)) / kDegree;
    EXPECT_NEAR(speed, 30.0, 1.5);
}

TEST_F(PlatformSweepTest, ANotReadyPlatformIsRefusedWithWhatIsMissing) {
    core::NullProgress progress;
    const PlatformSweepResult result = runPlatformSweep(*client_, quickPlan(), progress);
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.error.kind, PlcErrorKind::Rejected);
    EXPECT_NE(result.error.message.find("drive enabled"), std::string::npos) << result.error.message;
    EXPECT_NE(result.error.message.find("homed"), std::string::npos);
    EXPECT_TRUE(result.angles.empty());
}

TEST_F(PlatformSweepTest, ALatchedHeartbeatLossMustBeResetFirst) {
    enableAndHome();
    plc_.dropConnection();  // the PC goes quiet for longer than the 1 s watchdog
    std::this_thread::sleep_for(std::chrono::milliseconds(1300));
    ASSERT_TRUE(client_->connect());
    core::NullProgress progress;
    const PlatformSweepResult result = runPlatformSweep(*client_, quickPlan(), progress);
    EXPECT_EQ(result.error.kind, PlcErrorKind::Rejected);
    EXPECT_NE(result.error.message.find("heartbeat"), std::string::npos) << result.error.message;
    ASSERT_TRUE(client_->send(Command::ResetFault));
    EXPECT_TRUE(runPlatformSweep(*client_, quickPlan(), progress).completed);
}

TEST_F(PlatformSweepTest, CancelStopsThePlatformMidSweep) {
    enableAndHome();
    CancelAfter progress(0.3);
    const PlatformSweepResult result = runPlatformSweep(*client_, quickPlan(), progress);
    EXPECT_TRUE(result.cancelled);
    EXPECT_FALSE(result.completed);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // the controlled ramp ends
    const auto status = client_->poll();
    ASSERT_TRUE(status);
    EXPECT_FALSE(status->has(kMoving));
    EXPECT_TRUE(status->has(kInPosition)) << "stopped is in position where it stopped";
    EXPECT_FALSE(status->has(kSweepDone));
    EXPECT_LT(status->angleMdeg, 40'000);
}

// A PLC task that hangs before acknowledging the move: the sweep sends STOP, which is not
// acknowledged either, and says that the platform's state is unknown instead of "failed".
TEST_F(PlatformSweepTest, AnUnacknowledgedMoveSaysThePlatformStateIsUnknown) {
    enableAndHome();
    plc_.freezeProgram(true);
    core::NullProgress progress;
    const PlatformSweepResult result = runPlatformSweep(*client_, quickPlan(), progress);
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.error.kind, PlcErrorKind::AcknowledgeTimeout) << result.error.message;
    EXPECT_NE(result.error.message.find("the platform state is unknown"), std::string::npos) << result.error.message;
    plc_.freezeProgram(false);
}

// A PLC program that hangs mid-sweep still answers Modbus with its last status ("sweep active"):
// the sweep sees PLC_ALIVE stop counting and ends at once, instead of waiting for its timeout.
TEST_F(PlatformSweepTest, AProgramThatHangsMidSweepEndsTheSweepSayingSo) {
    enableAndHome();
    std::thread hang = onceAt(20.0, [this] { plc_.freezeProgram(true); });
    core::NullProgress progress;
    SweepPlan plan = quickPlan();
    plan.timeoutMargin = std::chrono::milliseconds(60'000);  // a timeout would say something else
    const PlatformSweepResult result = runPlatformSweep(*client_, plan, progress);
    hang.join();
    plc_.freezeProgram(false);
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.error.kind, PlcErrorKind::Aborted) << result.error.message;
    EXPECT_NE(result.error.message.find("PLC_ALIVE has not changed"), std::string::npos) << result.error.message;
    EXPECT_NE(result.error.message.find("the platform state is unknown"), std::string::npos) << result.error.message;
}

TEST_F(PlatformSweepTest, ADriveFaultAbortsTheSweepWithItsCode) {
    enableAndHome();
    std::thread fault = onceAt(20.0, [this] { plc_.setDriveFault(0x7500); });
    core::NullProgress progress;
    const PlatformSweepResult result = runPlatformSweep(*client_, quickPlan(), progress);
    fault.join();
    EXPECT_FALSE(result.completed);
    EXPECT_EQ(result.error.kind, PlcErrorKind::Aborted);
    EXPECT_NE(result.error.message.find(std::to_string(0x7500)), std::string::npos) << result.error.message;
}

}  // namespace
}  // namespace wltcl::hardware

namespace wltcl::hardware {
namespace {

TEST(SweepPlanWindowTest, APlanIsNarrowedToTheWindowWithinTheOperatorsLimits) {
    SweepPlan plan;  // 0-180 deg
    plan.startMdeg = 20'000;  // an operator's limit
    const SweepPlan narrowed = narrowedTo(plan, {8.6, 171.4});
    EXPECT_EQ(narrowed.startMdeg, 20'000);
    EXPECT_EQ(narrowed.endMdeg, 171'400);
    EXPECT_EQ(narrowed.speedMdps, plan.speedMdps);
    const SweepPlan apart = narrowedTo(plan, {5.0, 10.0});  // no overlap: the plan stays
    EXPECT_EQ(apart.startMdeg, plan.startMdeg);
    EXPECT_EQ(apart.endMdeg, plan.endMdeg);
    EXPECT_EQ(coveringWindow(plan, {5.0004, 10.0004}).endMdeg, 10'001);  // rounded outwards
}

}  // namespace
}  // namespace wltcl::hardware
