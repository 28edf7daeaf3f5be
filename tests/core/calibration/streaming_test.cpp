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

}  // namespace
}  // namespace wltcl::core
