#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wltcl::hardware {

// The Lakibeam 1 MSOP packet (hardware-interface.md 2.2): 1206 bytes, little-endian; 12 blocks
// of 16 returns, a u32 microsecond stamp, the factory word 0x4037.
constexpr std::size_t kMsopPacketBytes = 1206;
constexpr std::size_t kMsopBlocks = 12;
constexpr std::size_t kMsopPointsPerBlock = 16;
constexpr std::uint16_t kMsopBlockFlag = 0xEEFF;
constexpr std::uint16_t kMsopFactoryWord = 0x4037;
constexpr std::uint16_t kMsopInvalidAzimuth = 0xFFFF;

struct MsopReturn {
    std::uint16_t distanceMm = 0;  // strongest return; 0 = none
    std::uint8_t rssi = 0;
    std::uint16_t secondDistanceMm = 0;
    std::uint8_t secondRssi = 0;
};

struct MsopBlock {
    bool valid = false;               // flag 0xEEFF and a real azimuth
    std::uint16_t azimuth = 0;        // 0.01 deg of the block's first return
    std::array<MsopReturn, kMsopPointsPerBlock> returns{};
};

struct MsopPacket {
    std::array<MsopBlock, kMsopBlocks> blocks{};
    std::uint32_t timestampUs = 0;
};

// Decodes with explicit little-endian reads. Returns nothing for a wrong length or factory word
// (the reason in `problem`); blocks with a wrong flag or the 0xFFFF azimuth are marked invalid.
std::optional<MsopPacket> decodeMsop(const std::uint8_t* data, std::size_t size, std::string* problem = nullptr);

// The inverse, for the simulated LiDAR and the tests.
std::vector<std::uint8_t> encodeMsop(const MsopPacket& packet);

// One decoded return with its own angle and time.
struct LidarPoint {
    double azimuthDegrees = 0.0;
    double rangeMetres = 0.0;
    std::uint8_t rssi = 0;
    std::uint64_t sensorTimeUs = 0;  // unwrapped
    std::uint32_t revolution = 0;
    std::uint64_t pcTimeUs = 0;      // sensorTimeUs on the PC clock, set by the receiver
};

// Turns a packet stream into points: per-point azimuth interpolated within each block (the
// block step; the next packet's first block for the last one), per-point time from consecutive
// stamps, the u32 clock unwrapped, revolutions counted at the 0 deg crossing, lost packets
// detected from azimuth gaps. Memory stays bounded whatever arrives.
class MsopDecoder {
public:
    struct Statistics {
        std::uint64_t packets = 0, malformed = 0, invalidBlocks = 0, lostPackets = 0, outOfOrder = 0;
        // The sensor's clock started again (a reboot, a power dip): its stamp fell back by more
        // than any late packet could. The stream starts afresh from that packet.
        std::uint64_t restarts = 0;
    };

    // Feeds one datagram; points of the previous packet are appended to `points` (a packet is
    // completed when the next one tells its last block's step and its time span). Returns
    // whether the datagram was accepted as the newest packet.
    bool feed(const std::uint8_t* data, std::size_t size, std::vector<LidarPoint>& points);
    // The unwrapped stamp of the newest accepted packet, for mapping the sensor clock.
    std::uint64_t newestStampUs() const { return heldTime_; }
    // Emits the held packet with the last known steps.
    void flush(std::vector<LidarPoint>& points);
    const Statistics& statistics() const { return statistics_; }

private:
    void emitPacket(const MsopPacket& packet, std::uint64_t start, std::uint64_t next, std::optional<std::uint16_t> nextAzimuth,
              std::vector<LidarPoint>& points);

    std::optional<MsopPacket> held_;
    std::uint64_t heldTime_ = 0;
    std::uint64_t lastSpan_ = 5333;        // us per packet at 36 000 points/s
    std::uint32_t lastStep_ = 0;           // 0.01 deg per block, from the last packet seen
    std::uint32_t lastStamp_ = 0;
    std::uint64_t wraps_ = 0;
    bool started_ = false;
    std::uint32_t revolution_ = 0;
    double lastAngle_ = -1.0;
    Statistics statistics_;
};

}  // namespace wltcl::hardware
