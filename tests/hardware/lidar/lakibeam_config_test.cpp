// The LiDAR's HTTP configuration, client against the stub web server over real HTTP on loopback.
#include <gtest/gtest.h>

#include <QHostAddress>
#include <QThread>

#include "wltcl/hardware/lidar/lakibeam_config.h"
#include "wltcl/hardware/lidar/lakibeam_http_stub.h"
#include "wltcl/hardware/lidar/lakibeam_receiver.h"
#include "wltcl/hardware/simulation/simulated_devices.h"

namespace wltcl::hardware {
namespace {

LakibeamConfigClient clientFor(quint16 port, int attempts = 3, int timeoutMs = 1000) {
    LakibeamConfigClient::Settings settings;
    settings.base = QUrl(QStringLiteral("http://127.0.0.1:%1").arg(port));
    settings.attempts = attempts;
    settings.timeout = std::chrono::milliseconds(timeoutMs);
    return LakibeamConfigClient(settings);
}

TEST(LakibeamConfigTest, TheOverviewReportsTheSensorsSettings) {
    LakibeamHttpStub stub;
    ASSERT_TRUE(stub.start()) << stub.error().toStdString();
    auto client = clientFor(stub.port());
    const auto overview = client.overview();
    ASSERT_TRUE(overview) << client.lastError().toStdString();
    EXPECT_EQ(overview->scanFrequencyHz, 25);
    EXPECT_TRUE(overview->laserEnabled);
    EXPECT_FALSE(overview->laserStopped());
    EXPECT_DOUBLE_EQ(overview->resolutionDegrees, 0.25);
    EXPECT_EQ(overview->scanStartDegrees, 45);
    EXPECT_EQ(overview->scanStopDegrees, 315);
    EXPECT_EQ(overview->hostPort, 2368);
}

TEST(LakibeamConfigTest, SettingsAreChangedOnTheSensor) {
    LakibeamHttpStub stub;
    ASSERT_TRUE(stub.start());
    auto client = clientFor(stub.port());
    ASSERT_TRUE(client.setScanFrequency(10)) << client.lastError().toStdString();
    ASSERT_TRUE(client.setScanRange(60, 300)) << client.lastError().toStdString();
    ASSERT_TRUE(client.setLaserEnabled(false));
    const auto state = stub.state();
    EXPECT_EQ(state.scanFrequencyHz, 10);
    EXPECT_EQ(state.scanStartDegrees, 60);
    EXPECT_EQ(state.scanStopDegrees, 300);
    EXPECT_FALSE(state.laserEnabled);
    EXPECT_TRUE(client.overview()->laserStopped()) << "resolution 4.00 means the laser is stopped";
}

TEST(LakibeamConfigTest, ValuesTheSdkRefusesAreNeverSent) {
    LakibeamHttpStub stub;
    ASSERT_TRUE(stub.start());
    auto client = clientFor(stub.port());
    EXPECT_FALSE(client.setScanFrequency(15));
    EXPECT_TRUE(client.lastError().contains(QStringLiteral("10, 20, 25 or 30"))) << client.lastError().toStdString();
    EXPECT_FALSE(client.setScanRange(30, 200));
    EXPECT_FALSE(client.setScanRange(200, 100));
    EXPECT_TRUE(client.lastError().contains(QStringLiteral("45..315"))) << client.lastError().toStdString();
    EXPECT_EQ(stub.requestsSeen(), 0);
}

TEST(LakibeamConfigTest, DroppedRequestsAreRetried) {
    LakibeamHttpStub stub;
    ASSERT_TRUE(stub.start());
    stub.dropRequests(3);  // one request in three gets an answer, as while streaming
    auto patient = clientFor(stub.port(), 3);
    EXPECT_TRUE(patient.setScanFrequency(20)) << patient.lastError().toStdString();
    EXPECT_EQ(stub.state().scanFrequencyHz, 20);
    auto hasty = clientFor(stub.port(), 1);
    EXPECT_FALSE(hasty.setScanFrequency(30));
    EXPECT_TRUE(hasty.lastError().contains(QStringLiteral("/api/v1/sensor/scanfreq"))) << hasty.lastError().toStdString();
}

TEST(LakibeamConfigTest, ASlowSensorTimesOutWithAClearError) {
    LakibeamHttpStub stub;
    ASSERT_TRUE(stub.start());
    stub.setReplyDelay(800);
    auto client = clientFor(stub.port(), 2, 150);
    EXPECT_FALSE(client.overview());
    EXPECT_TRUE(client.lastError().startsWith(QStringLiteral("GET http://127.0.0.1"))) << client.lastError().toStdString();
}

TEST(LakibeamConfigTest, AnAbsentSensorIsReportedNotHung) {
    auto client = clientFor(1, 2, 300);
    EXPECT_FALSE(client.setLaserEnabled(true));
    EXPECT_FALSE(client.lastError().isEmpty());
}

// The simulated devices sending to a receiver of our own.
class SimulatedLidarTest : public ::testing::Test {
protected:
    void start(bool laserEnabled) {
        receiver.setQueueing(true);  // the tests read the stream directly, as a sweep does
        ASSERT_TRUE(receiver.start(QHostAddress::LocalHost, 0));
        SimulatedDevices::Settings settings;
        settings.lidarPort = receiver.boundPort();
        settings.laserEnabled = laserEnabled;
        ASSERT_TRUE(devices.start(settings)) << devices.error();
    }
    LakibeamReceiver receiver;
    SimulatedDevices devices;
};

TEST_F(SimulatedLidarTest, ItArrivesWithTheLaserOffUntilEnabledOverHttp) {
    ASSERT_NO_FATAL_FAILURE(start(false));
    QThread::msleep(300);
    EXPECT_EQ(receiver.statistics().packets, 0u);
    auto client = clientFor(devices.lidarHttpPort());
    ASSERT_TRUE(client.overview()->laserStopped());
    ASSERT_TRUE(client.setLaserEnabled(true)) << client.lastError().toStdString();
    for (int i = 0; i < 100 && receiver.statistics().packets < 20; ++i) QThread::msleep(20);
    EXPECT_GE(receiver.statistics().packets, 20u);
}

// Revolutions the receiver counts in `seconds` of data, after dropping what came before.
double revolutionsPerSecond(LakibeamReceiver& receiver, double seconds) {
    receiver.takePoints();
    QThread::msleep(static_cast<unsigned long>(seconds * 1000));
    const std::vector<LidarPoint> points = receiver.takePoints();
    if (points.size() < 2) return 0.0;
    const double span = static_cast<double>(points.back().sensorTimeUs - points.front().sensorTimeUs) * 1e-6;
    return static_cast<double>(points.back().revolution - points.front().revolution) / span;
}

TEST_F(SimulatedLidarTest, ItTurnsAtTheScanFrequencySetOverHttp) {
    ASSERT_NO_FATAL_FAILURE(start(true));
    EXPECT_NEAR(revolutionsPerSecond(receiver, 0.8), 25.0, 2.5);
    auto client = clientFor(devices.lidarHttpPort());
    ASSERT_TRUE(client.setScanFrequency(10)) << client.lastError().toStdString();
    QThread::msleep(100);
    EXPECT_NEAR(revolutionsPerSecond(receiver, 0.8), 10.0, 1.5);
    EXPECT_EQ(client.overview()->scanFrequencyHz, 10);
}

}  // namespace
}  // namespace wltcl::hardware
