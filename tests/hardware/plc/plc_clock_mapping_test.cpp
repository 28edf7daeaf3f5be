// The PLC's angle clock mapped to the PC clock, kept across sweeps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "wltcl/hardware/plc/plc_clock_mapping.h"

namespace wltcl::hardware {
namespace {

constexpr std::uint64_t kPcStartUs = 5'000'000'000;  // the PC clock when the PLC read 0 ms

// Polls every 50 ms for `seconds`, each status arriving `delayUs` after its angle was latched.
// Returns how far the last mapped latch time was from the truth, in microseconds.
double pollFor(PlcClockMapping& mapping, std::uint32_t& plcMs, double seconds, std::uint64_t delayUs,
               std::uint64_t pcStartUs = kPcStartUs) {
    double error = 0.0;
    for (int i = 0; i < static_cast<int>(seconds * 20); ++i, plcMs += 50) {
        const std::uint64_t latchedPcUs = pcStartUs + std::uint64_t{plcMs} * 1000;
        const auto reading = mapping.observe(plcMs, latchedPcUs + delayUs);
        error = std::abs(static_cast<double>(reading.pcUs) - static_cast<double>(latchedPcUs));
    }
    return error;
}

TEST(PlcClockMappingTest, ASweepStartedOnAStarvedPcKeepsTheDelayLearnedBeforeIt) {
    // The first seconds of a sweep arrive 30 ms late (the PC was busy): a mapping that starts with
    // the sweep takes the lateness for the link's delay; the one kept from the polls before it
    // does not move.
    PlcClockMapping kept;
    std::uint32_t plcMs = 0;
    pollFor(kept, plcMs, 20.0, 1'000);
    std::uint32_t sweepStartMs = plcMs;
    EXPECT_LT(pollFor(kept, plcMs, 3.0, 30'000), 2'000.0);

    PlcClockMapping fresh;
    EXPECT_GT(pollFor(fresh, sweepStartMs, 3.0, 30'000), 25'000.0);
}

TEST(PlcClockMappingTest, APlcWhoseClockStepsBackHasRestartedAndIsMappedAfresh) {
    PlcClockMapping mapping;
    std::uint32_t plcMs = 100'000;
    pollFor(mapping, plcMs, 10.0, 1'000);
    EXPECT_EQ(mapping.restarts(), 0u);

    // The PLC came back with its clock at 0, an hour later on the PC clock.
    std::uint32_t restartedMs = 0;
    const std::uint64_t pcAfterRestartUs = kPcStartUs + 3'600'000'000ull;
    EXPECT_LT(pollFor(mapping, restartedMs, 5.0, 1'000, pcAfterRestartUs), 2'000.0);
    EXPECT_EQ(mapping.restarts(), 1u);
}

TEST(PlcClockMappingTest, TheMillisecondCounterRollingOverIsNotARestart) {
    // 49.7 days after its start the PLC's counter passes 2^32 ms and reads small again.
    PlcClockMapping mapping;
    std::uint32_t plcMs = 0xFFFFFFFFu - 2'000;
    double error = 0.0;
    for (std::uint64_t elapsedUs = 0; elapsedUs < 5'000'000; elapsedUs += 50'000, plcMs += 50) {
        const std::uint64_t latchedPcUs = kPcStartUs + elapsedUs;
        const auto reading = mapping.observe(plcMs, latchedPcUs + 1'000);
        error = std::max(error, std::abs(static_cast<double>(reading.pcUs) - static_cast<double>(latchedPcUs)));
    }
    EXPECT_LT(plcMs, 10'000u);  // it did roll over
    EXPECT_EQ(mapping.restarts(), 0u);
    EXPECT_LT(error, 2'000.0);
}

}  // namespace
}  // namespace wltcl::hardware
