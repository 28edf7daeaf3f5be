// The LiDAR path on the real wire protocol: a simulated Lakibeam 1 sends MSOP packets over UDP
// on loopback; the receiver decodes them on its own thread.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <QUdpSocket>

#include <cmath>

#include "wltcl/hardware/lidar/lakibeam_receiver.h"
#include "wltcl/hardware/lidar/simulated_lakibeam.h"

namespace wltcl::hardware {
namespace {

double profileRange(double azimuth) { return 2.0 + azimuth / 360.0; }

std::vector<LidarPoint> collect(LakibeamReceiver& receiver, std::size_t wanted) {
    std::vector<LidarPoint> points;
    QElapsedTimer timer;
    timer.start();
    while (points.size() < wanted && timer.elapsed() < 10000) {
        QCoreApplication::processEvents();
        auto more = receiver.takePoints();
        points.insert(points.end(), more.begin(), more.end());
        if (more.empty()) QThread::msleep(5);
    }
    return points;
}

TEST(LakibeamUdpTest, PacketsSentOverLoopbackArriveDecoded) {
    LakibeamReceiver receiver;
    receiver.setQueueing(true);
    ASSERT_TRUE(receiver.start(QHostAddress::LocalHost, 0)) << receiver.errorString().toStdString();
    ASSERT_NE(receiver.boundPort(), 0);
    SimulatedLakibeam lidar([](double azimuth, std::uint64_t) {
        return SimulatedLakibeam::Return{profileRange(azimuth), 90};
    });
    ASSERT_EQ(lidar.send(QHostAddress::LocalHost, receiver.boundPort(), 200), 200);
    // The last packet waits for its successor, so 199 packets come out.
    const auto points = collect(receiver, 199 * 192);
    ASSERT_EQ(points.size(), 199u * 192u);
    for (const auto& p : points) {
        ASSERT_NEAR(p.rangeMetres, profileRange(p.azimuthDegrees), 0.0015) << p.azimuthDegrees;
        ASSERT_EQ(p.rssi, 90);
    }
    EXPECT_EQ(receiver.statistics().packets, 200u);
    EXPECT_EQ(receiver.statistics().lostPackets, 0u);
    EXPECT_EQ(points.back().revolution, 199u * 192u / 3600u);  // 10 Hz: 3600 points a turn
}

TEST(LakibeamUdpTest, HostileDatagramsAreCountedAndIgnored) {
    LakibeamReceiver receiver;
    receiver.setQueueing(true);
    ASSERT_TRUE(receiver.start(QHostAddress::LocalHost, 0));
    QUdpSocket attacker;
    const QByteArray junk(1500, '\x5a');
    for (int i = 0; i < 50; ++i) attacker.writeDatagram(junk.left(i * 30), QHostAddress::LocalHost, receiver.boundPort());
    SimulatedLakibeam lidar([](double, std::uint64_t) { return SimulatedLakibeam::Return{3.0, 10}; });
    lidar.send(QHostAddress::LocalHost, receiver.boundPort(), 3);
    const auto points = collect(receiver, 2 * 192);
    EXPECT_EQ(points.size(), 2u * 192u);
    QElapsedTimer timer;
    timer.start();
    while (receiver.statistics().malformed < 50 && timer.elapsed() < 5000) QThread::msleep(5);
    EXPECT_EQ(receiver.statistics().malformed, 50u);
}

// Only the configured sensor feeds a sweep: the same packets from another sender are counted
// and dropped.
TEST(LakibeamUdpTest, PacketsFromAnotherSenderThanTheSensorAreDropped) {
    SimulatedLakibeam lidar([](double, std::uint64_t) { return SimulatedLakibeam::Return{3.0, 10}; });
    LakibeamReceiver elsewhere;
    elsewhere.setSensorAddress(QHostAddress(QStringLiteral("192.168.198.2")));
    elsewhere.setQueueing(true);
    ASSERT_TRUE(elsewhere.start(QHostAddress::LocalHost, 0));
    lidar.send(QHostAddress::LocalHost, elsewhere.boundPort(), 20);
    QElapsedTimer timer;
    timer.start();
    while (elsewhere.foreignDatagrams() < 20 && timer.elapsed() < 5000) QThread::msleep(5);
    EXPECT_EQ(elsewhere.foreignDatagrams(), 20u);
    EXPECT_TRUE(elsewhere.takePoints().empty());
    EXPECT_EQ(elsewhere.statistics().packets, 0u);

    LakibeamReceiver here;
    here.setSensorAddress(QHostAddress::LocalHost);
    here.setQueueing(true);
    ASSERT_TRUE(here.start(QHostAddress::LocalHost, 0));
    lidar.send(QHostAddress::LocalHost, here.boundPort(), 3);
    EXPECT_EQ(collect(here, 2 * 192).size(), 2u * 192u);
    EXPECT_EQ(here.foreignDatagrams(), 0u);
}

TEST(LakibeamUdpTest, ABusyPortIsReportedNotIgnored) {
    QUdpSocket holder;
    ASSERT_TRUE(holder.bind(QHostAddress::LocalHost, 0));
    LakibeamReceiver receiver;
    EXPECT_FALSE(receiver.start(QHostAddress::LocalHost, holder.localPort()));
    EXPECT_TRUE(receiver.errorString().startsWith(QStringLiteral("cannot bind")));
}

// While no sweep runs nothing is kept: packets are decoded and counted (the clock mapping goes on
// learning), but an idle receiver's memory does not grow with the stream.
TEST(LakibeamUdpTest, AnIdleReceiverCountsPacketsButKeepsNoPoints) {
    LakibeamReceiver receiver;
    ASSERT_TRUE(receiver.start(QHostAddress::LocalHost, 0));
    EXPECT_FALSE(receiver.queueing());
    SimulatedLakibeam lidar([](double, std::uint64_t) { return SimulatedLakibeam::Return{3.0, 10}; });
    lidar.send(QHostAddress::LocalHost, receiver.boundPort(), 50);
    QElapsedTimer timer;
    timer.start();
    while (receiver.statistics().packets < 50 && timer.elapsed() < 5000) QThread::msleep(5);
    EXPECT_EQ(receiver.statistics().packets, 50u);
    EXPECT_TRUE(receiver.takePoints().empty());
    EXPECT_EQ(receiver.droppedPoints(), 0u) << "points not kept are not losses";

    receiver.setQueueing(true);
    lidar.send(QHostAddress::LocalHost, receiver.boundPort(), 3);
    EXPECT_EQ(collect(receiver, 3 * 192).size(), 3u * 192u);
    receiver.setQueueing(false);
    lidar.send(QHostAddress::LocalHost, receiver.boundPort(), 3);
    QThread::msleep(100);
    EXPECT_TRUE(receiver.takePoints().empty());
}

}  // namespace
}  // namespace wltcl::hardware
