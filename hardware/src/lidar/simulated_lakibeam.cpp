#include "wltcl/hardware/lidar/simulated_lakibeam.h"

#include <QUdpSocket>

#include <cmath>

#include "wltcl/hardware/lidar/msop_packet.h"

namespace wltcl::hardware {

SimulatedLakibeam::SimulatedLakibeam(Profile profile, double scanFrequencyHz)
    : profile_(std::move(profile)), stepHundredths_(scanFrequencyHz) {}  // 0.01 deg/Hz x frequency

std::vector<std::uint8_t> SimulatedLakibeam::nextPacket() {
    MsopPacket packet;
    packet.timestampUs = static_cast<std::uint32_t>(timeUs_ & 0xFFFFFFFFull);
    const double pointPeriodUs = 1e6 / 36000.0;
    for (std::size_t b = 0; b < kMsopBlocks; ++b) {
        MsopBlock& block = packet.blocks[b];
        block.valid = true;
        block.azimuth = static_cast<std::uint16_t>(std::lround(azimuth_) % 36000);
        for (std::size_t i = 0; i < kMsopPointsPerBlock; ++i) {
            const double angle = std::fmod(azimuth_ + i * stepHundredths_, 36000.0) / 100.0;
            const Return r = profile_(angle, timeUs_ + static_cast<std::uint64_t>((b * 16 + i) * pointPeriodUs));
            block.returns[i] = {static_cast<std::uint16_t>(std::lround(r.rangeMetres * 1000.0)), r.rssi, 0, 0};
        }
        azimuth_ = std::fmod(azimuth_ + kMsopPointsPerBlock * stepHundredths_, 36000.0);
    }
    timeUs_ += static_cast<std::uint64_t>(std::lround(192 * pointPeriodUs));
    return encodeMsop(packet);
}

int SimulatedLakibeam::send(const QHostAddress& host, quint16 port, int packets) {
    QUdpSocket socket;
    int sent = 0;
    for (int i = 0; i < packets; ++i) {
        const auto bytes = nextPacket();
        if (socket.writeDatagram(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()), host, port) ==
            static_cast<qint64>(bytes.size()))
            ++sent;
    }
    return sent;
}

}  // namespace wltcl::hardware
