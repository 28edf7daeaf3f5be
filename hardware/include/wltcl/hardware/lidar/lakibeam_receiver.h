#pragma once

#include <QHostAddress>
#include <QObject>

#include <atomic>
#include <mutex>
#include <vector>

#include "wltcl/core/measurement/clock_mapper.h"
#include "wltcl/hardware/lidar/msop_packet.h"

class QThread;
class QUdpSocket;

namespace wltcl::hardware {

// Receives the Lakibeam 1 UDP stream on its own thread (hardware-interface.md 2.2): binds
// host:port (port 0 picks a free one), asks for a large socket buffer, decodes every datagram and
// queues the points while queueing is on (a sweep armed it). The queue is bounded: when nobody
// takes points, the oldest go and are counted, so hostile or unread traffic cannot grow memory.
// While queueing is off, packets are still decoded, counted and used for the clock mapping, but
// their points are not kept: an idle receiver holds nothing. Every point also gets its time on the
// PC clock: the sensor clock is mapped by the smallest arrival delay (core::ClockMapper).
class LakibeamReceiver : public QObject {
    Q_OBJECT
public:
    explicit LakibeamReceiver(QObject* parent = nullptr);
    ~LakibeamReceiver() override;

    // Starts the receiving thread; false (with the reason in errorString) when the bind fails.
    bool start(const QHostAddress& address = QHostAddress::Any, quint16 port = 2368);
    void stop();
    quint16 boundPort() const { return boundPort_; }
    QString errorString() const { return error_; }

    // Accepts datagrams only from this sender (the configured sensor); others are counted and
    // dropped, so no other host on the network can feed points into a sweep. A null address
    // (the default) accepts any sender. Call before start().
    void setSensorAddress(const QHostAddress& sensor) { sensor_ = sensor; }
    std::uint64_t foreignDatagrams() const { return foreign_.load(); }

    // Queue points from now on (true), or stop queueing and drop what is queued (false). Off
    // until turned on: the sweep turns it on at its start and off at its end.
    void setQueueing(bool on);
    bool queueing() const { return queueing_.load(); }

    // Moves the queued points out.
    std::vector<LidarPoint> takePoints();
    MsopDecoder::Statistics statistics() const;
    std::uint64_t droppedPoints() const;
    // PC time (pcClockMicroseconds) of the newest valid packet; 0 before the first one. A sweep
    // uses it to notice a silent LiDAR.
    std::uint64_t lastPacketPcUs() const { return lastPacketPcUs_.load(); }

    // About 2 min of data. Beyond it the oldest half goes at once (a drop per datagram would
    // move the whole queue every 0.3 ms).
    static constexpr std::size_t kMaximumQueuedPoints = 4'000'000;

signals:
    void pointsAvailable();

private:
    void readPending();

    QThread* thread_ = nullptr;
    QUdpSocket* socket_ = nullptr;
    quint16 boundPort_ = 0;
    QString error_;
    mutable std::mutex mutex_;
    MsopDecoder decoder_;
    core::ClockMapper clock_;
    std::atomic<std::uint64_t> lastPacketPcUs_{0};
    std::vector<LidarPoint> queue_;
    std::uint64_t dropped_ = 0;
    std::uint64_t restartsSeen_ = 0;
    QHostAddress sensor_;
    std::atomic<std::uint64_t> foreign_{0};
    std::atomic<bool> queueing_{false};
};

}  // namespace wltcl::hardware
