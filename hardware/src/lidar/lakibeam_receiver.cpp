#include "wltcl/hardware/lidar/lakibeam_receiver.h"

#include <QNetworkDatagram>
#include <QThread>
#include <QUdpSocket>
#include <QVariant>

#include "wltcl/hardware/common/pc_clock.h"

namespace wltcl::hardware {
namespace {

constexpr int kReceiveBufferBytes = 4 * 1024 * 1024;

}  // namespace

LakibeamReceiver::LakibeamReceiver(QObject* parent) : QObject(parent) {}

LakibeamReceiver::~LakibeamReceiver() { stop(); }

bool LakibeamReceiver::start(const QHostAddress& address, quint16 port) {
    stop();
    thread_ = new QThread;
    socket_ = new QUdpSocket;
    if (!socket_->bind(address, port)) {
        error_ = tr("cannot bind %1:%2: %3").arg(address.toString()).arg(port).arg(socket_->errorString());
        delete socket_;
        socket_ = nullptr;
        delete thread_;
        thread_ = nullptr;
        return false;
    }
    socket_->setSocketOption(QAbstractSocket::ReceiveBufferSizeSocketOption, QVariant(kReceiveBufferBytes));
    boundPort_ = socket_->localPort();
    socket_->moveToThread(thread_);
    connect(socket_, &QUdpSocket::readyRead, socket_, [this] { readPending(); }, Qt::DirectConnection);
    connect(thread_, &QThread::finished, socket_, &QObject::deleteLater);
    thread_->start();
    return true;
}

void LakibeamReceiver::stop() {
    if (!thread_) return;
    thread_->quit();
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
    socket_ = nullptr;  // deleted by deleteLater as the thread finished
}

void LakibeamReceiver::readPending() {
    std::vector<LidarPoint> points;
    while (socket_->hasPendingDatagrams()) {
        const QNetworkDatagram datagram = socket_->receiveDatagram(kMsopPacketBytes + 64);
        const std::uint64_t arrivedUs = pcClockMicroseconds();
        if (!sensor_.isNull() && !datagram.senderAddress().isEqual(sensor_, QHostAddress::TolerantConversion)) {
            ++foreign_;
            continue;
        }
        const QByteArray data = datagram.data();
        std::lock_guard<std::mutex> lock(mutex_);
        std::size_t before = points.size();
        const bool accepted =
            decoder_.feed(reinterpret_cast<const std::uint8_t*>(data.constData()), static_cast<std::size_t>(data.size()), points);
        if (decoder_.statistics().restarts != restartsSeen_) {
            // The sensor's clock started again: the points of the packet before the restart keep
            // the old mapping, and the clock is mapped afresh from this packet on.
            restartsSeen_ = decoder_.statistics().restarts;
            for (std::size_t i = before; i < points.size(); ++i) points[i].pcTimeUs = clock_.toPc(points[i].sensorTimeUs);
            before = points.size();
            clock_ = core::ClockMapper();
        }
        if (accepted) {
            clock_.observe(decoder_.newestStampUs(), arrivedUs);
            lastPacketPcUs_ = arrivedUs;
        }
        for (std::size_t i = before; i < points.size(); ++i) points[i].pcTimeUs = clock_.toPc(points[i].sensorTimeUs);
    }
    if (points.empty() || !queueing_) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!queueing_) return;  // turned off while this batch was decoded
        queue_.insert(queue_.end(), points.begin(), points.end());
        if (queue_.size() > kMaximumQueuedPoints) {
            const std::size_t excess = queue_.size() - kMaximumQueuedPoints / 2;
            queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(excess));
            dropped_ += excess;
        }
    }
    emit pointsAvailable();
}

void LakibeamReceiver::setQueueing(bool on) {
    std::lock_guard<std::mutex> lock(mutex_);
    queueing_ = on;
    if (!on) std::vector<LidarPoint>().swap(queue_);
}

std::vector<LidarPoint> LakibeamReceiver::takePoints() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<LidarPoint> points;
    points.swap(queue_);
    return points;
}

MsopDecoder::Statistics LakibeamReceiver::statistics() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return decoder_.statistics();
}

std::uint64_t LakibeamReceiver::droppedPoints() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return dropped_;
}

}  // namespace wltcl::hardware
