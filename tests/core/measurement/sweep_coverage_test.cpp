// Holes in a sweep: where lost packets or lines dropped off speed leave the vehicle unseen.
#include <gtest/gtest.h>

#include <cmath>

#include "wltcl/core/measurement/sweep_assembler.h"
#include "wltcl/core/measurement/sweep_coverage.h"

namespace wltcl::core {
namespace {

constexpr double kStep = 0.3 * M_PI / 180.0;  // a standard sweep: 7.5 deg/s at 25 Hz
constexpr std::size_t kSamples = 1440;
constexpr std::size_t kPointsPerLine = 1000;

// `count` lines 0.3 deg apart, each with all its samples and 1000 points.
std::vector<SweepLine> steadySweep(std::size_t count) {
    std::vector<SweepLine> lines;
    for (std::size_t i = 0; i < count; ++i) lines.push_back({0.5 + kStep * static_cast<double>(i), kSamples, i * kPointsPerLine});
    return lines;
}

std::vector<int> pointsOfLines(std::size_t first, std::size_t last) {
    return {static_cast<int>(first * kPointsPerLine + 10), static_cast<int>(last * kPointsPerLine + 10)};
}

TEST(SweepCoverageTest, ASteadySweepHasNoHoles) {
    const std::vector<SweepLine> lines = steadySweep(400);
    EXPECT_TRUE(coverageHoles(lines, 0, lines.size() - 1).empty());
    EXPECT_FALSE(largestHoleAcross(lines, pointsOfLines(100, 300)).has_value());
}

TEST(SweepCoverageTest, LinesLostTogetherAreOneHoleOfThatManyLines) {
    std::vector<SweepLine> lines = steadySweep(400);
    lines.erase(lines.begin() + 200, lines.begin() + 205);  // a quarter of a second unplugged
    const auto hole = largestHoleAcross(lines, pointsOfLines(100, 300));
    ASSERT_TRUE(hole.has_value());
    EXPECT_NEAR(hole->missingLines, 5.0, 1e-9);
    EXPECT_NEAR(hole->fromPhi, 0.5 + 199 * kStep, 1e-9);
    EXPECT_NEAR(hole->toPhi, 0.5 + 205 * kStep, 1e-9);
}

TEST(SweepCoverageTest, ShortLinesCountByTheSamplesTheyLack) {
    std::vector<SweepLine> lines = steadySweep(400);
    for (std::size_t i = 150; i < 154; ++i) lines[i].samples = kSamples / 2;  // half of each of four lines lost
    const auto hole = largestHoleAcross(lines, pointsOfLines(100, 300));
    ASSERT_TRUE(hole.has_value());
    EXPECT_NEAR(hole->missingLines, 2.0, 1e-9);
}

TEST(SweepCoverageTest, AFewSamplesShortIsALineBoundaryNotALoss) {
    std::vector<SweepLine> lines = steadySweep(400);
    for (std::size_t i = 0; i < lines.size(); i += 2) lines[i].samples = kSamples - 12;
    EXPECT_FALSE(largestHoleAcross(lines, pointsOfLines(100, 300)).has_value());
}

TEST(SweepCoverageTest, AHoleAwayFromTheVehicleDoesNotCount) {
    std::vector<SweepLine> lines = steadySweep(400);
    lines.erase(lines.begin() + 40, lines.begin() + 50);
    EXPECT_FALSE(largestHoleAcross(lines, pointsOfLines(200, 300)).has_value());
    // Right at the vehicle's first line, it hides where the vehicle begins: it counts.
    EXPECT_TRUE(largestHoleAcross(lines, pointsOfLines(40, 300)).has_value());
}

TEST(SweepCoverageTest, TheSpeedWanderingWithinTheAssemblersToleranceIsNoHole) {
    std::vector<SweepLine> lines = steadySweep(400);
    double phi = 0.5;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        lines[i].phi = phi;
        phi += kStep * (1.0 + 0.05 * std::sin(0.1 * static_cast<double>(i)));
    }
    EXPECT_FALSE(largestHoleAcross(lines, pointsOfLines(0, 399)).has_value());
}

// The assembler records each kept line with its samples and its first point, so a lost packet
// shows as a short line at the right place in the cloud.
TEST(SweepCoverageTest, TheAssemblerRecordsTheLinesItKeeps) {
    constexpr double kSpeed = 0.1;  // rad/s
    SweepAssembler assembler(LidarMounting{}, kSpeed);
    RawSweep sweep;
    for (std::uint64_t t = 0; t <= 2'000'000; t += 10'000) assembler.addAngle({t, kSpeed * 1e-6 * static_cast<double>(t), t});
    std::vector<RawSample> samples;
    for (std::uint32_t line = 1; line <= 10; ++line)
        for (std::uint32_t i = 0; i < 100; ++i) {
            if (line == 5 && i >= 60) continue;  // a packet lost
            samples.push_back({line * 100'000u + i * 1000u, 0.01f * static_cast<float>(i), 5.0f, 100, line});
        }
    assembler.addSamples(samples);
    const Cloud cloud = assembler.finish();
    const std::vector<SweepLine>& lines = assembler.keptLines();
    ASSERT_EQ(lines.size(), 10u);
    EXPECT_EQ(lines[4].samples, 60u);
    EXPECT_EQ(lines[5].firstPoint, 460u);
    EXPECT_NEAR(lines[5].phi, kSpeed * 0.6, 1e-9);
    EXPECT_EQ(cloud.size(), 960u);
    const auto hole = largestHoleAcross(lines, {0, 959});
    ASSERT_TRUE(hole.has_value());
    EXPECT_NEAR(hole->missingLines, 0.4, 1e-9);
}

}  // namespace
}  // namespace wltcl::core
