// The long-arm rotating 2-D LiDAR recording (SCVision/LongarmLiDAR, no licence stated: internal
// testing only): 41 lines of a 682-beam scanner over a 3 deg platform turn, looking at a flat
// board 2.3 m away. Too short a sweep and too few boards for a full calibration, so the solver
// runs in planarity-only mode and must make the board flatter.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "wltcl/core/calibration/platform_calibration.h"

namespace wltcl::core {
namespace {

const std::filesystem::path kRecording = std::filesystem::path(WLTCL_SHARED_DATA_DIR) / "rotating2d" /
                                         "longarm_calib_batchScanned20191114103039.txt";

// Row 0: beam angles in degrees (after three header fields); rows 1..: index, time in ms, platform
// angle in degrees, then one range in metres per beam. Beam 0 deg looks away from the axis, so
// theta = 90 deg + beam angle in our convention.
RawSweep readLongarmRecording(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::string line;
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
        rows.push_back(row);
    }
    RawSweep sweep;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        const auto timeUs = static_cast<std::uint64_t>(rows[r][1] * 1000.0);
        sweep.angles.push_back({timeUs, rows[r][2] * M_PI / 180.0});
        for (std::size_t b = 3; b < rows[r].size(); ++b)
            sweep.samples.push_back({timeUs, static_cast<float>((90.0 + rows[0][b]) * M_PI / 180.0),
                                     static_cast<float>(rows[r][b]), 0, static_cast<std::uint32_t>(r)});
    }
    return sweep;
}

TEST(RealRecordingTest, LongArmBoardBecomesFlatter) {
    if (!std::filesystem::exists(kRecording)) GTEST_SKIP() << "third-party recording absent: " << kRecording;
    const RawSweep sweep = readLongarmRecording(kRecording);
    ASSERT_EQ(sweep.angles.size(), 41u);
    CalibrationSettings settings;
    settings.planarityOnly = true;
    settings.assembly.speedTolerance = 1e9;  // a hand-turned platform: keep every line
    settings.initial.translation = Eigen::Vector3d(0.0, 0.0, 0.18);  // the authors' 0.18 m arm
    const auto board = SelectionRegion::box({2.0, -1.5, -0.5}, {2.6, 1.5, 0.5});
    const CalibrationResult result = calibratePlatform({sweep}, {board}, settings);
    std::cout << "long-arm board planarity RMS " << result.rmsBefore * 1e3 << " mm -> " << result.rmsAfter * 1e3
              << " mm over " << result.boards[0].points << " points\n";
    EXPECT_GT(result.boards[0].points, 5000u);
    EXPECT_LT(result.rmsAfter, result.rmsBefore);
    EXPECT_FALSE(result.observable);
}

}  // namespace
}  // namespace wltcl::core
