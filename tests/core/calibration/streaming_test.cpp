#include <gtest/gtest.h>

#include <random>

#include "wltcl/core/measurement/clock_mapper.h"
#include "wltcl/core/measurement/sweep_assembler.h"
#include "wltcl/core/simulation/raw_sweep_simulator.h"

namespace wltcl::core {
namespace {

TEST(SweepAssemblerTest, StreamingGivesTheBatchCloudAndWaitsOnlyForTheNextReading) {
    const TriangleMesh boards = calibrationBoards(4, 51);
    const RayCaster caster(boards);
    RawScanSettings scan;
    scan.thetaStepDegrees = 1.0;
    scan.sweepDegrees = 60.0;
    LidarMounting mounting;
    mounting.translation = Eigen::Vector3d(0.0, 0.0, 0.12);
    const RawSweep sweep = simulateRawSweep(caster, boards, scan, mounting, 3);
    const Cloud batch = assembleSweep(sweep, mounting);

    SweepAssembler assembler(mounting, scan.speedDegreesPerSecond * M_PI / 180.0);
    std::size_t nextAngle = 0;
    std::size_t chunkStart = 0;
    // Feed as the devices would: LiDAR packets of 192 samples, angle readings when due.
    while (chunkStart < sweep.samples.size()) {
        const std::size_t end = std::min(sweep.samples.size(), chunkStart + 192);
        std::vector<RawSample> packet(sweep.samples.begin() + static_cast<std::ptrdiff_t>(chunkStart),
                                      sweep.samples.begin() + static_cast<std::ptrdiff_t>(end));
        while (nextAngle < sweep.angles.size() && sweep.angles[nextAngle].timeUs <= packet.back().timeUs)
            assembler.addAngle(sweep.angles[nextAngle++]);
        assembler.addSamples(packet);
        // Only samples newer than the last reading wait: at most one reading period.
        if (nextAngle > 0 && nextAngle < sweep.angles.size()) {
            const std::uint64_t lastReading = sweep.angles[nextAngle - 1].timeUs;
            for (std::size_t i = end - assembler.pendingSamples(); i < end; ++i)
                ASSERT_GT(sweep.samples[i].timeUs, lastReading);
        }
        chunkStart = end;
    }
    while (nextAngle < sweep.angles.size()) assembler.addAngle(sweep.angles[nextAngle++]);
    const Cloud streamed = assembler.finish();
    ASSERT_EQ(streamed.size(), batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) ASSERT_LT((streamed[i].getVector3fMap() - batch[i].getVector3fMap()).norm(), 1e-5f);
    EXPECT_EQ(assembler.raw().samples.size(), sweep.samples.size());
}

// A platform at a steady 30 deg/s read every 50 ms, whose readings' PC times jump by 4 ms once
// (the clock mapping learning a shorter link delay), with one LiDAR line per 40 ms.
RawSweep steadySweepWithAMappingJump(bool plcTimeKnown) {
    RawSweep sweep;
    const double speed = 30.0 * M_PI / 180.0 / 1e6;  // rad per microsecond
    for (std::uint64_t i = 0; i <= 60; ++i) {
        const std::uint64_t device = i * 50'000;
        const std::uint64_t pc = 1'000'000 + device + (i >= 30 ? 0 : 4'000);
        sweep.angles.push_back({pc, speed * static_cast<double>(device), plcTimeKnown ? device + 7 : 0});
    }
    for (std::uint32_t line = 0; line < 70; ++line)
        for (int k = 0; k < 10; ++k)
            sweep.samples.push_back({1'010'000 + line * 40'000ull + static_cast<std::uint64_t>(k) * 1000, 0.1f * static_cast<float>(k), 5.0f, 50, line});
    return sweep;
}

std::size_t linesDroppedBy(const RawSweep& sweep) {
    SweepAssembler assembler(LidarMounting{}, 30.0 * M_PI / 180.0);
    for (const AngleSample& angle : sweep.angles) assembler.addAngle(angle);
    assembler.addSamples(sweep.samples);
    assembler.finish();
    return assembler.linesOffSpeed();
}

TEST(SweepAssemblerTest, AJumpOfTheClockMappingDropsNoLineWhenThePlcTimeIsKnown) {
    // On PC times alone the interval across the jump lasts 46 ms and reads 9 % fast: its lines go.
    EXPECT_GT(linesDroppedBy(steadySweepWithAMappingJump(false)), 0u);
    const RawSweep sweep = steadySweepWithAMappingJump(true);
    EXPECT_EQ(linesDroppedBy(sweep), 0u);
    // The batch assembly of a saved sweep agrees.
    const Cloud batch = assembleSweep(sweep, LidarMounting{});
    SweepAssembler assembler(LidarMounting{}, 30.0 * M_PI / 180.0);
    for (const AngleSample& angle : sweep.angles) assembler.addAngle(angle);
    assembler.addSamples(sweep.samples);
    EXPECT_EQ(assembler.finish().size(), batch.size());
    EXPECT_GT(assembler.linesKept(), 60u);
}

TEST(ClockMapperTest, MinimumLatencyFilterFollowsOffsetAndDrift) {
    std::mt19937_64 random(5);
    std::exponential_distribution<double> latency(1.0 / 1500.0);  // mean 1.5 ms on top of 150 us
    ClockMapper mapper;
    const double offset = 5'000'000.0, drift = 50e-6;
    double worst = 0.0;
    for (std::uint64_t device = 0; device < 60'000'000; device += 1000) {
        const double truePc = static_cast<double>(device) * (1.0 + drift) + offset;
        mapper.observe(device, static_cast<std::uint64_t>(truePc + 150.0 + latency(random)));
        if (device > 10'000'000)
            worst = std::max(worst, std::abs(static_cast<double>(mapper.toPc(device)) - truePc));
    }
    EXPECT_LT(worst, 400.0);  // microseconds, against 1.5 ms of mean network delay
    EXPECT_NEAR(mapper.driftPpm(), 50.0, 5.0);
}

// A PC starved for seconds (every packet of several windows 50-80 ms late) must not move the
// mapping: the sweep's points would take the platform angle of 50 ms later, 1.5 deg at 30 deg/s.
TEST(ClockMapperTest, WindowsInWhichEveryPacketCameLateDoNotMoveTheMapping) {
    std::mt19937_64 random(7);
    std::exponential_distribution<double> latency(1.0 / 1500.0);
    std::uniform_real_distribution<double> starved(50'000.0, 80'000.0);
    ClockMapper mapper;
    const double offset = 2'000'000.0, drift = 20e-6;
    double worst = 0.0;
    for (std::uint64_t device = 0; device < 60'000'000; device += 1000) {
        const bool late = device >= 40'000'000 && device < 48'000'000;
        const double truePc = static_cast<double>(device) * (1.0 + drift) + offset;
        mapper.observe(device, static_cast<std::uint64_t>(truePc + 150.0 + (late ? starved(random) : latency(random))));
        if (device > 40'000'000) worst = std::max(worst, std::abs(static_cast<double>(mapper.toPc(device)) - truePc));
    }
    EXPECT_LT(worst, 1000.0);  // microseconds; without the envelope the late windows pull it by ~10 ms
}

}  // namespace
}  // namespace wltcl::core
