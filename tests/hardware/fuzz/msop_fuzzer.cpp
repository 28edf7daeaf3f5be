// libFuzzer target for the MSOP parser: whatever arrives on UDP port 2368 must neither crash the
// decoder, nor read out of bounds, nor yield a point outside the sensor's geometry. The input is
// either raw datagrams or, to get past the factory-word check quickly, edits to valid packets.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "wltcl/hardware/lidar/msop_packet.h"

namespace {

using namespace wltcl::hardware;

std::vector<std::uint8_t> validPacket(std::uint16_t azimuth, std::uint32_t stamp) {
    MsopPacket packet;
    packet.timestampUs = stamp;
    for (std::size_t b = 0; b < kMsopBlocks; ++b) {
        packet.blocks[b].valid = true;
        packet.blocks[b].azimuth = static_cast<std::uint16_t>((azimuth + b * 400) % 36000);
        for (auto& r : packet.blocks[b].returns) r = {3000, 90, 0, 0};
    }
    return encodeMsop(packet);
}

void check(const std::vector<LidarPoint>& points) {
    for (const LidarPoint& p : points)
        if (!(p.azimuthDegrees >= 0.0 && p.azimuthDegrees < 360.0) || !(p.rangeMetres > 0.0 && p.rangeMetres <= 65.535))
            __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string problem;
    (void)decodeMsop(data, size, &problem);
    if (size == 0) return 0;

    MsopDecoder decoder;
    std::vector<LidarPoint> points;
    if (data[0] & 1) {
        // Raw datagrams: the next byte gives the length of each (times 8, so 1206 is reachable).
        for (std::size_t at = 1; at + 1 < size;) {
            const std::size_t length = std::min<std::size_t>(std::size_t{data[at]} * 8 + data[at + 1] % 8, size - at - 2);
            decoder.feed(data + at + 2, length, points);
            at += 2 + length;
        }
    } else {
        // Valid packets in sequence, with the input's bytes written over them at chosen offsets.
        std::uint32_t stamp = 0xFFFFF000u;  // the u32 clock wraps within the run
        std::uint16_t azimuth = 35000;
        for (std::size_t at = 1; at + 3 < size; at += 4) {
            std::vector<std::uint8_t> packet = validPacket(azimuth, stamp);
            const std::size_t offset = (std::size_t{data[at]} << 8 | data[at + 1]) % kMsopPacketBytes;
            packet[offset] = data[at + 2];
            decoder.feed(packet.data(), packet.size(), points);
            stamp += 5333 * (1 + data[at + 3] % 3);
            azimuth = static_cast<std::uint16_t>((azimuth + 4800 * (1 + data[at + 3] % 2)) % 36000);
        }
    }
    decoder.flush(points);
    check(points);
    const auto& statistics = decoder.statistics();
    if (statistics.packets + statistics.malformed + statistics.outOfOrder > size) __builtin_trap();
    return 0;
}
