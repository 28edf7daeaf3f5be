#include "wltcl/hardware/lidar/msop_packet.h"

#include <cmath>

namespace wltcl::hardware {
namespace {

std::uint16_t read16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t read32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
}
void write16(std::uint8_t* p, std::uint16_t v) {
    p[0] = static_cast<std::uint8_t>(v);
    p[1] = static_cast<std::uint8_t>(v >> 8);
}
void write32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

constexpr std::uint32_t kFullCircle = 36000;

// A step between blocks is a few tenths of a degree; anything past this is a gap.
constexpr std::uint32_t kMaximumBlockStep = 1000;

}  // namespace

std::optional<MsopPacket> decodeMsop(const std::uint8_t* data, std::size_t size, std::string* problem) {
    if (size != kMsopPacketBytes) {
        if (problem) *problem = "length " + std::to_string(size) + ", expected 1206";
        return std::nullopt;
    }
    if (read16(data + 1204) != kMsopFactoryWord) {
        if (problem) *problem = "factory word is not 0x4037";
        return std::nullopt;
    }
    MsopPacket packet;
    for (std::size_t b = 0; b < kMsopBlocks; ++b) {
        const std::uint8_t* block = data + 100 * b;
        MsopBlock& out = packet.blocks[b];
        out.azimuth = read16(block + 2);
        out.valid = read16(block) == kMsopBlockFlag && out.azimuth != kMsopInvalidAzimuth && out.azimuth < kFullCircle;
        for (std::size_t i = 0; i < kMsopPointsPerBlock; ++i) {
            const std::uint8_t* r = block + 4 + 6 * i;
            out.returns[i] = {read16(r), r[2], read16(r + 3), r[5]};
        }
    }
    packet.timestampUs = read32(data + 1200);
    return packet;
}

std::vector<std::uint8_t> encodeMsop(const MsopPacket& packet) {
    std::vector<std::uint8_t> data(kMsopPacketBytes, 0);
    for (std::size_t b = 0; b < kMsopBlocks; ++b) {
        std::uint8_t* block = data.data() + 100 * b;
        const MsopBlock& in = packet.blocks[b];
        write16(block, in.valid ? kMsopBlockFlag : 0x0000);
        write16(block + 2, in.azimuth);
        for (std::size_t i = 0; i < kMsopPointsPerBlock; ++i) {
            std::uint8_t* r = block + 4 + 6 * i;
            write16(r, in.returns[i].distanceMm);
            r[2] = in.returns[i].rssi;
            write16(r + 3, in.returns[i].secondDistanceMm);
            r[5] = in.returns[i].secondRssi;
        }
    }
    write32(data.data() + 1200, packet.timestampUs);
    write16(data.data() + 1204, kMsopFactoryWord);
    return data;
}

// A stamp this far behind the newest one is a restarted sensor clock, not a late packet.
constexpr std::uint32_t kRestartJumpUs = 1'000'000;

bool MsopDecoder::feed(const std::uint8_t* data, std::size_t size, std::vector<LidarPoint>& points) {
    const auto packet = decodeMsop(data, size);
    if (!packet) {
        ++statistics_.malformed;
        return false;
    }
    ++statistics_.packets;
    // Unwrap the stamp: a drop of more than half the range is the u32 roll-over.
    std::uint64_t time = packet->timestampUs;
    if (started_) {
        if (packet->timestampUs < lastStamp_ && lastStamp_ - packet->timestampUs > 0x80000000u) ++wraps_;
        else if (packet->timestampUs + kRestartJumpUs < lastStamp_) {
            // Not a late packet (those are milliseconds late on a LAN) but a clock that started
            // again: dropping everything older than the last stamp would lose up to 36 minutes.
            flush(points);
            ++statistics_.restarts;
            wraps_ = 0;
            time = packet->timestampUs;
        } else if (packet->timestampUs < lastStamp_) {
            ++statistics_.outOfOrder;
            return false;  // late: its neighbours are already out
        }
    }
    started_ = true;
    lastStamp_ = packet->timestampUs;
    time += wraps_ << 32;
    for (const auto& block : packet->blocks)
        if (!block.valid) ++statistics_.invalidBlocks;

    std::optional<std::uint16_t> firstAzimuth;
    if (packet->blocks[0].valid) firstAzimuth = packet->blocks[0].azimuth;
    if (held_) {
        // The expected first azimuth follows the held packet's last block by one step.
        const MsopBlock& last = held_->blocks[kMsopBlocks - 1];
        if (firstAzimuth && last.valid && lastStep_ > 0) {
            const std::uint32_t gap = (std::uint32_t{*firstAzimuth} + kFullCircle - last.azimuth) % kFullCircle;
            std::uint64_t lost = gap > lastStep_ + lastStep_ / 2 ? gap / (lastStep_ * kMsopBlocks) : 0;
            // The azimuth gap forgets whole revolutions; the stamps do not (a cable pulled for
            // a quarter of a second loses several).
            if (lastSpan_ > 0 && time > heldTime_ + lastSpan_ + lastSpan_ / 2)
                lost = std::max<std::uint64_t>(lost, (time - heldTime_ + lastSpan_ / 2) / lastSpan_ - 1);
            statistics_.lostPackets += lost;
        }
        const bool contiguous = firstAzimuth && last.valid &&
                                (std::uint32_t{*firstAzimuth} + kFullCircle - last.azimuth) % kFullCircle <= kMaximumBlockStep;
        emitPacket(*held_, heldTime_, time, contiguous ? firstAzimuth : std::nullopt, points);
        if (time > heldTime_ && time - heldTime_ < 10 * lastSpan_) lastSpan_ = time - heldTime_;
    }
    held_ = packet;
    heldTime_ = time;
    for (std::size_t b = 0; b + 1 < kMsopBlocks; ++b)
        if (packet->blocks[b].valid && packet->blocks[b + 1].valid) {
            const std::uint32_t step = (std::uint32_t{packet->blocks[b + 1].azimuth} + kFullCircle - packet->blocks[b].azimuth) % kFullCircle;
            if (step > 0 && step <= kMaximumBlockStep) lastStep_ = step;
        }
    return true;
}

void MsopDecoder::flush(std::vector<LidarPoint>& points) {
    if (!held_) return;
    emitPacket(*held_, heldTime_, heldTime_ + lastSpan_, std::nullopt, points);
    held_.reset();
}

void MsopDecoder::emitPacket(const MsopPacket& packet, std::uint64_t start, std::uint64_t next,
                       std::optional<std::uint16_t> nextAzimuth, std::vector<LidarPoint>& points) {
    const double span = static_cast<double>(next > start ? next - start : lastSpan_);
    for (std::size_t b = 0; b < kMsopBlocks; ++b) {
        const MsopBlock& block = packet.blocks[b];
        if (!block.valid) continue;
        std::uint32_t step = lastStep_;
        const std::optional<std::uint16_t> following =
            b + 1 < kMsopBlocks ? (packet.blocks[b + 1].valid ? std::optional<std::uint16_t>(packet.blocks[b + 1].azimuth) : std::nullopt)
                                : nextAzimuth;
        if (following) {
            const std::uint32_t s = (std::uint32_t{*following} + kFullCircle - block.azimuth) % kFullCircle;
            if (s > 0 && s <= kMaximumBlockStep) step = s;
        }
        for (std::size_t i = 0; i < kMsopPointsPerBlock; ++i) {
            const double angle = std::fmod(block.azimuth + i * step / 16.0, static_cast<double>(kFullCircle)) / 100.0;
            if (lastAngle_ >= 0.0 && angle < lastAngle_ - 180.0) ++revolution_;  // crossed 0 deg
            lastAngle_ = angle;
            const MsopReturn& r = block.returns[i];
            if (r.distanceMm == 0) continue;
            const std::size_t k = b * kMsopPointsPerBlock + i;
            points.push_back({angle, r.distanceMm / 1000.0, r.rssi,
                              start + static_cast<std::uint64_t>(span * static_cast<double>(k) / 192.0), revolution_});
        }
    }
}

}  // namespace wltcl::hardware
