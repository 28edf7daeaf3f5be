#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "wltcl/core/world_frame/board_rim.h"
#include "wltcl/core/world_frame/known_circle_fit.h"

namespace wltcl::core {
namespace {

// Rim points of a 0.18 m disc at `centre`, seen over the bearings [from, to], each displaced by
// its own noise: `along` along the sight (+x, the scanner far to -x), `across` across it.
std::vector<RimPoint> noisyRim(const Eigen::Vector2d& centre, double from, double to, int count, double along,
                               double across, std::mt19937_64& random) {
    std::normal_distribution<double> unit(0.0, 1.0);
    std::vector<RimPoint> rim;
    for (int i = 0; i < count; ++i) {
        const double bearing = from + (to - from) * i / (count - 1);
        RimPoint point;
        point.alongSight = Eigen::Vector2d::UnitX();
        point.sigmaAlong = along;
        point.sigmaAcross = across;
        point.position = centre + 0.18 * Eigen::Vector2d(std::cos(bearing), std::sin(bearing)) +
                         Eigen::Vector2d(along * unit(random), across * unit(random));
        rim.push_back(point);
    }
    return rim;
}

TEST(KnownCircleFitTest, TheStatedSigmaCoversTheErrorItMakes) {
    std::mt19937_64 random(11);
    int within = 0, trials = 400;
    double squares = 0.0, sigmas = 0.0;
    for (int trial = 0; trial < trials; ++trial) {
        const KnownCircleFit fit = fitKnownCircle(noisyRim({0.3, -0.2}, 0.0, 2 * M_PI * 11 / 12, 12, 0.01, 0.004, random), 0.18);
        const double error = (fit.centre - Eigen::Vector2d(0.3, -0.2)).norm();
        within += error <= 3.0 * fit.sigma();
        squares += error * error;
        sigmas += fit.sigma();
    }
    EXPECT_GE(within, trials * 97 / 100);
    // Honest, not merely safe: the stated sigma is the size of the real scatter, not ten times it.
    EXPECT_NEAR(sigmas / trials, std::sqrt(squares / trials), 0.5 * std::sqrt(squares / trials));
}

TEST(KnownCircleFitTest, ARimSeenOnOneSideOnlyIsUncertainAlongTheArc) {
    // Only a short near arc (facing the scanner at -x) was seen: it pins the centre along x, but
    // hardly across, where the circle may slide along itself.
    auto rim = [](double from, double to) {
        std::mt19937_64 random(12);
        auto points = noisyRim({0, 0}, from, to, 6, 0.0, 0.0, random);  // exact points, stated sigma 5 mm
        for (auto& p : points) p.sigmaAlong = p.sigmaAcross = 0.005;
        return fitKnownCircle(points, 0.18);
    };
    const KnownCircleFit nearArc = rim(0.9 * M_PI, 1.1 * M_PI), allRound = rim(0.0, 2 * M_PI * 5 / 6);
    EXPECT_GT(std::sqrt(nearArc.covariance(1, 1)), 3.0 * std::sqrt(allRound.covariance(1, 1)));
    EXPECT_LT(nearArc.covariance(0, 0), nearArc.covariance(1, 1));
}

TEST(KnownCircleFitTest, ARimPointFarOffTheCircleDoesNotMoveTheCentre) {
    std::mt19937_64 random(13);
    auto rim = noisyRim({0, 0}, 0.0, 2 * M_PI * 9 / 10, 10, 0.002, 0.002, random);
    rim[3].position += Eigen::Vector2d(0.12, 0.05);  // a stray bright point taken for a row end
    const KnownCircleFit fit = fitKnownCircle(rim, 0.18);
    EXPECT_LT(fit.centre.norm(), 0.005);
    EXPECT_EQ(fit.inliers, 9u);
}

TEST(BoardRimTest, RowsAreToldApartByTheirBeamAngleWhateverTheRangeNoise) {
    // Three rows across a 0.2 m disc 8 m from the sensor's foot; each row's points scattered
    // along the sight by 2 cm, more than the 1 cm between rows, which only the beam angle separates.
    BoardSamples samples;
    samples.sensorFoot = Eigen::Vector2d(-8.0, 0.0);
    std::mt19937_64 random(14);
    std::normal_distribution<double> noise(0.0, 0.02);
    for (int row = -1; row <= 1; ++row)
        for (int i = -8; i <= 8; ++i) {
            const double range = 8.0 + 0.01 * row, azimuth = 0.0015 * i;
            if (std::abs(range * std::sin(azimuth)) > 0.2) continue;
            samples.points.push_back(samples.sensorFoot +
                                     (range + noise(random)) * Eigen::Vector2d(std::cos(azimuth), std::sin(azimuth)));
            samples.beamAngles.push_back(1.2 + 0.001 * row);
        }
    const auto rim = rimFromScanRows(samples);
    ASSERT_EQ(rim.size(), 6u);  // two ends per row
    for (const auto& end : rim) {
        EXPECT_NEAR(std::abs(end.position.y()), 0.0015 * 8 * 8.5, 0.002);  // the last sample and half a step
        EXPECT_NEAR(end.sigmaAcross, 8.0 * 0.0015 / std::sqrt(12.0), 1e-3);
    }
}

}  // namespace
}  // namespace wltcl::core
