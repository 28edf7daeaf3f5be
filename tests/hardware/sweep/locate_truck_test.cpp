// "Locate truck" end to end on the real wire protocols: simulated PLC and LiDAR -> sweep ->
// assembled cloud -> world frame and crop from the commissioned site -> key points -> block R
// written into the PLC -> read back by the integrator's own tools, mbpoll and pymodbus.
#include <chrono>
#include <cmath>
#include <gtest/gtest.h>

#include <QCoreApplication>

#include <stdexcept>
#include <thread>

#include "../support/external_clients.h"
#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/hardware/plc/register_map.h"
#include "wltcl/hardware/publishing/plc_result_publisher.h"
#include "wltcl/hardware/publishing/register_codec.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/hardware/sweep/truck_locating.h"

namespace wltcl::hardware {
namespace {

using namespace testing;

class LocateTruckTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(receiver_.start(QHostAddress::LocalHost, 0)) << receiver_.errorString().toStdString();
        SimulatedDevices::Settings settings;
        settings.seed = 21;
        settings.lidarPort = receiver_.boundPort();
        ASSERT_TRUE(devices_.start(settings)) << devices_.error();
        site_ = core::commissionSite(devices_.bay(), 21);
        PlcClient::Settings client;
        client.port = devices_.plcPort();
        plc_ = std::make_unique<PlcClient>(client);
        ASSERT_TRUE(plc_->connect()) << plc_->lastError().message;
        publisher_ = std::make_unique<PlcResultPublisher>(*plc_);
        ASSERT_TRUE(publisher_->begin());
        // 15 deg/s (0.6 deg between lines): on a loaded CI machine the 30 deg/s quick sweep
        // sometimes loses too many lines for the locator.
        settings_.plan.speedMdps = 15'000;
        settings_.plan.accelerationMdps2 = 60'000;
        // The 500 ms silence rule is SweepOrchestratorTest's; here a machine busy enough to
        // starve the in-process LiDAR for half a second (a build beside the tests) must not turn
        // a locate test into a silence test.
        settings_.lidarSilenceLimit = std::chrono::milliseconds(3000);
    }

    LocateTruckOutcome locate(core::Progress& progress) {
        SweepOrchestrator orchestrator(receiver_, settings_);
        return locateTruck(*plc_, orchestrator, site_, core::CompartmentLocator(), publisher_.get(), progress);
    }

    std::uint16_t publishedStatus() { return devices_.plc().resultBlock()[1]; }

    LakibeamReceiver receiver_;
    SimulatedDevices devices_;
    core::Site site_;
    std::unique_ptr<PlcClient> plc_;
    std::unique_ptr<PlcResultPublisher> publisher_;
    ScanSettings settings_;
};

template <typename Condition>
void waitUntil(Condition condition, std::chrono::seconds limit = std::chrono::seconds(60)) {
    const auto deadline = std::chrono::steady_clock::now() + limit;
    while (!condition() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

// A locating step that takes its time (a dense cloud, a slow machine): the progress reports of
// the locating stage take 600 ms each, 1.8-2.4 s in all.
class SlowLocating final : public core::Progress {
public:
    void report(double fraction, std::string_view) override {
        if (fraction >= 0.8 && reports_++ < 4) std::this_thread::sleep_for(std::chrono::milliseconds(600));
    }
    bool cancelRequested() const override { return false; }

private:
    int reports_ = 0;
};

std::vector<double> cornersMm(const core::LocatorResult& result) {
    std::vector<double> values;
    for (const auto& point : result.keyPoints)
        for (int axis = 0; axis < 3; ++axis) values.push_back(static_cast<float>(point[axis] * 1000.0));
    return values;
}

TEST_F(LocateTruckTest, TheRobotsToolsReadTheCornersOfTheTruckJustScanned) {
    core::NullProgress progress;
    const LocateTruckOutcome outcome = locate(progress);
    ASSERT_TRUE(outcome.located()) << outcome.summary;
    EXPECT_EQ(outcome.published, ResultStatus::Ok);
    EXPECT_FALSE(outcome.publishFailed);
    const auto& truth = devices_.bay().scene.truth;
    const core::AddScore score =
        core::scoreKeyPoints(outcome.result->keyPoints, truth.keyPoints, truth.forward, truth.length, truth.width, truth.height);
    EXPECT_TRUE(score.correctAt(0.05)) << "ADD " << score.add << " m; the site was measured, not taken from the truth";
    EXPECT_EQ(publishedStatus(), static_cast<std::uint16_t>(ResultStatus::Ok));

    const std::vector<double> expected = cornersMm(*outcome.result);
    // One connection per MB_SERVER instance, as on the S7-1200: the PC hangs up first.
    publisher_.reset();
    plc_.reset();
    if (haveMbpoll()) {
        const std::string output = runCommand(mbpollCornersCommand(devices_.plcPort()));
        const std::vector<double> values = mbpollValues(output);
        ASSERT_EQ(values.size(), 24u) << output;
        for (std::size_t i = 0; i < 24; ++i) EXPECT_NEAR(values[i], expected[i], 0.1) << "mbpoll value " << i;  // it prints 6 digits
    }
    if (havePymodbus()) {
        const std::string output = pymodbusCorners(devices_.plcPort());
        const std::vector<double> values = parseValues(output, 24);
        ASSERT_EQ(values.size(), 24u) << output;
        for (std::size_t i = 0; i < 24; ++i) EXPECT_NEAR(values[i], expected[i], 1e-2) << "pymodbus value " << i;
    }
    if (!haveMbpoll() || !havePymodbus()) GTEST_SKIP() << "mbpoll or pymodbus missing: run scripts/install-dependencies.sh";
}

TEST_F(LocateTruckTest, AnAbortedScanLeavesNoResultWhereTheLastCornersWere) {
    core::NullProgress progress;
    ASSERT_TRUE(locate(progress).located());
    const ResultBlock before = devices_.plc().resultBlock();

    // Mid-sweep by the platform's state, not by a fixed time (a loaded machine homes slower):
    // back at the start after the first run's sweep, then a third of the way through.
    std::thread estop([this] {
        waitUntil([this] { return devices_.plc().angleDegrees() < 5.0; });
        waitUntil([this] { return devices_.plc().angleDegrees() > 60.0; });
        devices_.plc().setEmergencyStop(true);
    });
    const LocateTruckOutcome aborted = locate(progress);
    estop.join();
    EXPECT_FALSE(aborted.located());
    EXPECT_NE(aborted.summary.find("emergency stop"), std::string::npos) << aborted.summary;
    const ResultBlock after = devices_.plc().resultBlock();
    EXPECT_EQ(after[1], static_cast<std::uint16_t>(ResultStatus::None));
    EXPECT_NE(after[0], before[0]) << "RESULT_SEQ moves on, so the robot sees the change";
    for (int i = 6; i < 54; ++i) EXPECT_EQ(after[static_cast<std::size_t>(i)], 0) << "corner register " << 100 + i;
}

// The PLC's watchdog (1 s here) must not trip while the PC locates: the heartbeat goes on.
TEST_F(LocateTruckTest, ALocateSlowerThanThePlcWatchdogKeepsTheHeartbeatGoing) {
    SlowLocating progress;
    const auto started = std::chrono::steady_clock::now();
    const LocateTruckOutcome outcome = locate(progress);
    ASSERT_TRUE(outcome.located()) << outcome.summary;
    ASSERT_GT(std::chrono::steady_clock::now() - started, std::chrono::milliseconds(1500));
    const auto status = plc_->poll();
    ASSERT_TRUE(status.has_value()) << plc_->lastError().message;
    EXPECT_FALSE(status->has(plc::kPcCommLost)) << "the PLC latched PC_COMM_LOST during the locate";
}

// Whatever the locator throws once the sweep is done (here from its progress reports, the seam
// a test has into it: an InputError from a cloud that passes the vehicle check, a bad_alloc on a
// huge one), the robot reads "no result" and the operator why; the program goes on.
class FailingLocating final : public core::Progress {
public:
    void report(double fraction, std::string_view) override {
        if (fraction > 0.85) throw std::runtime_error("the locator failed on purpose");  // inside the locating share
    }
    bool cancelRequested() const override { return false; }
};

TEST_F(LocateTruckTest, AnExceptionFromTheLocatorPublishesNoResultAndSaysWhy) {
    FailingLocating progress;
    const LocateTruckOutcome outcome = locate(progress);
    EXPECT_FALSE(outcome.located());
    EXPECT_FALSE(outcome.result.has_value());
    EXPECT_EQ(outcome.summary, "No compartment found: the locator failed on purpose");
    EXPECT_EQ(publishedStatus(), static_cast<std::uint16_t>(ResultStatus::KeyPointsFailed));
}

// A LiDAR cable pulled for a quarter of a second as the scan plane crosses the truck: a band of
// lines is missing, and its edge could pass for the truck's end. The operator is told why and
// the robot gets no corners.
TEST_F(LocateTruckTest, PacketsLostAcrossTheTruckWithholdTheResult) {
    const auto& truth = devices_.bay().scene.truth;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& point : truth.keyPoints) centre += point / static_cast<double>(truth.keyPoints.size());
    // The scan plane holds the platform's axis (y): a point lies in it at phi = atan2(-z, x).
    const Eigen::Vector3d inPlatform = devices_.bay().platformFromWorld * centre;
    double crossing = std::atan2(-inPlatform.z(), inPlatform.x()) * 180.0 / M_PI;
    if (crossing < 0.0) crossing += 180.0;
    std::thread unplug([&] {
        waitUntil([this] { return devices_.plc().angleDegrees() < 5.0; });
        waitUntil([&] { return devices_.plc().angleDegrees() > crossing; });
        devices_.lidar().setSilent(true);
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
        devices_.lidar().setSilent(false);
    });
    core::NullProgress progress;
    const LocateTruckOutcome outcome = locate(progress);
    unplug.join();
    ASSERT_TRUE(outcome.result.has_value()) << outcome.summary;
    EXPECT_TRUE(outcome.result->uncertain()) << outcome.summary;
    EXPECT_EQ(outcome.published, ResultStatus::Uncertain);
    EXPECT_NE(outcome.summary.find("the sweep misses"), std::string::npos) << outcome.summary;
    EXPECT_NE(outcome.summary.find("LiDAR packets were lost"), std::string::npos) << outcome.summary;
    EXPECT_GT(outcome.scan.lidar.lostPackets, 20u) << "a quarter of a second is about 47 packets";
    EXPECT_EQ(publishedStatus(), static_cast<std::uint16_t>(ResultStatus::Uncertain));
}

TEST_F(LocateTruckTest, AnEmptyBayIsReportedAsNoVehicle) {
    devices_.stop();
    SimulatedDevices::Settings settings;
    settings.seed = 21;
    settings.truck.reset();
    settings.lidarPort = receiver_.boundPort();
    ASSERT_TRUE(devices_.start(settings));
    PlcClient::Settings client;
    client.port = devices_.plcPort();
    plc_ = std::make_unique<PlcClient>(client);
    ASSERT_TRUE(plc_->connect());
    publisher_ = std::make_unique<PlcResultPublisher>(*plc_);
    ASSERT_TRUE(publisher_->begin());
    // The same sweep as for a truck: the bay's clutter (a person, a pallet, now and then) gives
    // thousands of points in the parking area, but no vehicle-sized object.
    core::NullProgress progress;
    const LocateTruckOutcome outcome = locate(progress);
    EXPECT_FALSE(outcome.located());
    EXPECT_FALSE(outcome.result.has_value()) << "the locator is not even tried";
    EXPECT_EQ(outcome.published, ResultStatus::NoVehicle) << outcome.summary;
    EXPECT_NE(outcome.summary.find("No vehicle: the largest object"), std::string::npos) << outcome.summary;
    EXPECT_GT(outcome.vehicle.size(), 500u) << "this bay's clutter is more points than a bare count could tell from a truck";
    EXPECT_EQ(publishedStatus(), static_cast<std::uint16_t>(ResultStatus::NoVehicle));
}

}  // namespace
}  // namespace wltcl::hardware
