#include <gtest/gtest.h>

#include "wltcl/hardware/lidar/msop_packet.h"

namespace wltcl::hardware {
namespace {

// A packet whose blocks start at `azimuth` (0.01 deg) and advance by `step`; every return at
// `distanceMm` except where noted.
MsopPacket makePacket(std::uint32_t azimuth, std::uint32_t step, std::uint32_t stamp, std::uint16_t distanceMm = 2500) {
    MsopPacket packet;
    for (std::size_t b = 0; b < kMsopBlocks; ++b) {
        packet.blocks[b].valid = true;
        packet.blocks[b].azimuth = static_cast<std::uint16_t>((azimuth + b * step) % 36000);
        for (auto& r : packet.blocks[b].returns) r = {distanceMm, 200, 0, 0};
    }
    packet.timestampUs = stamp;
    return packet;
}

// The packet as the sensor sends it, through the decoder.
bool feedPacket(MsopDecoder& decoder, const MsopPacket& packet, std::vector<LidarPoint>& points) {
    const auto bytes = encodeMsop(packet);
    return decoder.feed(bytes.data(), bytes.size(), points);
}

TEST(MsopPacketTest, EncodesAndDecodesLittleEndian) {
    const auto bytes = encodeMsop(makePacket(4500, 40, 123456));
    ASSERT_EQ(bytes.size(), 1206u);
    EXPECT_EQ(bytes[0], 0xFF);  // flag 0xEEFF read little-endian
    EXPECT_EQ(bytes[1], 0xEE);
    EXPECT_EQ(bytes[1204], 0x37);  // factory word 0x4037
    EXPECT_EQ(bytes[1205], 0x40);
    const auto packet = decodeMsop(bytes.data(), bytes.size());
    ASSERT_TRUE(packet);
    EXPECT_EQ(packet->timestampUs, 123456u);
    EXPECT_EQ(packet->blocks[3].azimuth, 4620);
    EXPECT_EQ(packet->blocks[3].returns[7].distanceMm, 2500);
    EXPECT_EQ(packet->blocks[3].returns[7].rssi, 200);
}

TEST(MsopPacketTest, RefusesWrongLengthAndFactoryWordAndMarksBadBlocks) {
    auto bytes = encodeMsop(makePacket(4500, 40, 1));
    std::string problem;
    EXPECT_FALSE(decodeMsop(bytes.data(), 1205, &problem));
    EXPECT_EQ(problem, "length 1205, expected 1206");
    bytes[1204] = 0x00;
    EXPECT_FALSE(decodeMsop(bytes.data(), bytes.size(), &problem));
    EXPECT_EQ(problem, "factory word is not 0x4037");
    bytes = encodeMsop(makePacket(4500, 40, 1));
    bytes[200] = 0x00;                       // block 2's flag
    bytes[302] = 0xFF, bytes[303] = 0xFF;    // block 3's azimuth 0xFFFF
    const auto packet = decodeMsop(bytes.data(), bytes.size());
    ASSERT_TRUE(packet);
    EXPECT_FALSE(packet->blocks[2].valid);
    EXPECT_FALSE(packet->blocks[3].valid);
    EXPECT_TRUE(packet->blocks[4].valid);
}

TEST(MsopDecoderTest, InterpolatesAnglesAndTimesAcrossPackets) {
    MsopDecoder decoder;
    std::vector<LidarPoint> points;
    const auto first = encodeMsop(makePacket(9000, 40, 1000));
    const auto second = encodeMsop(makePacket(9000 + 12 * 40, 40, 1000 + 5333));
    decoder.feed(first.data(), first.size(), points);
    EXPECT_TRUE(points.empty());  // held until the next packet tells its last step and span
    decoder.feed(second.data(), second.size(), points);
    ASSERT_EQ(points.size(), 192u);
    EXPECT_DOUBLE_EQ(points[0].azimuthDegrees, 90.0);
    EXPECT_DOUBLE_EQ(points[1].azimuthDegrees, 90.025);        // 0.4 deg per block of 16
    EXPECT_DOUBLE_EQ(points[191].azimuthDegrees, 90.0 + (11 * 40 + 15 * 2.5) / 100.0);
    EXPECT_EQ(points[0].sensorTimeUs, 1000u);
    EXPECT_EQ(points[96].sensorTimeUs, 1000u + 5333u / 2);
    EXPECT_DOUBLE_EQ(points[5].rangeMetres, 2.5);
    EXPECT_EQ(decoder.statistics().lostPackets, 0u);
}

TEST(MsopDecoderTest, HandlesTheAzimuthWrapAndCountsARevolution) {
    MsopDecoder decoder;
    std::vector<LidarPoint> points;
    const auto first = encodeMsop(makePacket(35800, 40, 0));  // blocks 35800..36240 -> wraps
    const auto second = encodeMsop(makePacket((35800 + 480) % 36000, 40, 5333));
    decoder.feed(first.data(), first.size(), points);
    decoder.feed(second.data(), second.size(), points);
    ASSERT_EQ(points.size(), 192u);
    EXPECT_NEAR(points[16 * 5].azimuthDegrees, 0.0, 1e-9);  // block 5 starts at 36000 = 0
    for (const auto& p : points) {
        EXPECT_GE(p.azimuthDegrees, 0.0);
        EXPECT_LT(p.azimuthDegrees, 360.0);
    }
    EXPECT_EQ(points.front().revolution + 1, points.back().revolution);
}

TEST(MsopDecoderTest, UnwrapsTheStampAndCountsLostLateAndMalformedPackets) {
    MsopDecoder decoder;
    std::vector<LidarPoint> points;
    auto feed = [&](const MsopPacket& p) { feedPacket(decoder, p, points); };
    feed(makePacket(9000, 40, 0xFFFFF000u));
    feed(makePacket(9480, 40, 0xFFFFF000u + 5333));             // wraps the u32 clock
    feed(makePacket(9960 + 480, 40, 0xFFFFF000u + 3 * 5333));   // one packet lost
    feed(makePacket(9480, 40, 0xFFFFF000u + 5333));             // a late duplicate
    const std::uint8_t junk[10] = {};
    decoder.feed(junk, sizeof junk, points);
    decoder.flush(points);
    EXPECT_EQ(decoder.statistics().lostPackets, 1u);
    EXPECT_EQ(decoder.statistics().outOfOrder, 1u);
    EXPECT_EQ(decoder.statistics().malformed, 1u);
    ASSERT_EQ(points.size(), 3u * 192u);
    EXPECT_GT(points.back().sensorTimeUs, 0x100000000ull);  // past the roll-over, unwrapped
    for (std::size_t i = 1; i < points.size(); ++i) EXPECT_GE(points[i].sensorTimeUs, points[i - 1].sensorTimeUs);
}

// A cable pulled for longer than a revolution: the azimuth comes back where it might have been
// one packet later, but the stamps tell how long the stream was gone.
TEST(MsopDecoderTest, PacketsLostOverWholeRevolutionsAreCountedFromTheStamps) {
    MsopDecoder decoder;
    std::vector<LidarPoint> points;
    auto feed = [&](const MsopPacket& p) { feedPacket(decoder, p, points); };
    // 75 packets of 12 blocks 0.4 deg apart make a revolution; two revolutions and one packet go.
    feed(makePacket(9000, 40, 1000));
    feed(makePacket(9480, 40, 1000 + 5333));
    feed(makePacket(9960 + 480, 40, 1000 + (2 + 151) * 5333));
    EXPECT_EQ(decoder.statistics().lostPackets, 151u);
}

// A sensor that rebooted starts its clock again: its packets are not "late" (before, every one
// was dropped as out of order until the clock passed the old stamp, up to 36 minutes).
TEST(MsopDecoderTest, ARestartedSensorClockStartsTheStreamAfreshInsteadOfDroppingIt) {
    MsopDecoder decoder;
    std::vector<LidarPoint> points;
    auto feed = [&](const MsopPacket& p) { return feedPacket(decoder, p, points); };
    feed(makePacket(9000, 40, 600'000'000u));
    feed(makePacket(9480, 40, 600'005'333u));
    EXPECT_TRUE(feed(makePacket(0, 40, 1'000u)));  // rebooted
    EXPECT_TRUE(feed(makePacket(480, 40, 6'333u)));
    EXPECT_TRUE(feed(makePacket(960, 40, 11'666u)));
    decoder.flush(points);
    EXPECT_EQ(decoder.statistics().restarts, 1u);
    EXPECT_EQ(decoder.statistics().outOfOrder, 0u);
    EXPECT_EQ(points.size(), 5u * 192u) << "every packet, before and after the reboot, gives its points";
}

}  // namespace
}  // namespace wltcl::hardware
