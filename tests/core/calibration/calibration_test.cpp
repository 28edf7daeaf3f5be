#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/measurement/raw_sweep_file.h"
#include "wltcl/core/simulation/raw_sweep_simulator.h"

namespace wltcl::core {
namespace {

constexpr double kDeg = M_PI / 180.0;

// The paper's Table III values as the truth.
LidarMounting paperMounting() {
    LidarMounting m;
    m.rotation = Eigen::Vector3d(-1.46, 5.36, -0.45) * kDeg;
    m.translation = Eigen::Vector3d(14.56, -0.16, 119.67) * 1e-3;
    return m;
}

TEST(MeasurementModelTest, GoldenPoints) {
    const LidarMounting none;
    // theta = 90 deg looks along the LiDAR's x; the platform at 90 deg turns x into -z.
    EXPECT_TRUE(platformPoint(2.0, 90 * kDeg, 0.0, none).isApprox(Eigen::Vector3d(2, 0, 0), 1e-12));
    EXPECT_TRUE(platformPoint(2.0, 0.0, 0.0, none).isApprox(Eigen::Vector3d(0, 2, 0), 1e-12));
    EXPECT_TRUE(platformPoint(2.0, 90 * kDeg, 90 * kDeg, none).isApprox(Eigen::Vector3d(0, 0, -2), 1e-12));
    LidarMounting offset;
    offset.translation = Eigen::Vector3d(0, 0, 0.12);
    EXPECT_TRUE(platformPoint(1.0, 90 * kDeg, 0.0, offset).isApprox(Eigen::Vector3d(1, 0, 0.12), 1e-12));
}

TEST(MeasurementModelTest, GaugeFixedMountingGivesTheSameCloudUpToTheAxis) {
    const LidarMounting truth = paperMounting();
    const LidarMounting fixed = fixGauge(truth);
    EXPECT_NEAR(fixed.rotation.y(), 0.0, 1e-12);
    EXPECT_NEAR(fixed.translation.y(), 0.0, 1e-12);
    // calibration.md section 4: w = (-1.418, 0, -0.448) deg, t = (3.32, 0, 120.51) mm.
    EXPECT_NEAR(fixed.rotation.x() / kDeg, -1.418, 0.002);
    EXPECT_NEAR(fixed.rotation.z() / kDeg, -0.448, 0.002);
    EXPECT_NEAR(fixed.translation.x() * 1e3, 3.32, 0.01);
    EXPECT_NEAR(fixed.translation.z() * 1e3, 120.51, 0.01);
    // Distances between points do not change: the two clouds differ by a rigid motion about y.
    const Eigen::Vector3d a = platformPoint(3.0, 100 * kDeg, 10 * kDeg, truth) - platformPoint(2.0, 200 * kDeg, 70 * kDeg, truth);
    const Eigen::Vector3d b = platformPoint(3.0, 100 * kDeg, 10 * kDeg, fixed) - platformPoint(2.0, 200 * kDeg, 70 * kDeg, fixed);
    EXPECT_NEAR(a.norm(), b.norm(), 1e-9);
    EXPECT_NEAR(a.y(), b.y(), 1e-9);
}

TEST(SensorClockTest, UnwrapsTheMicrosecondCounter) {
    SensorClockUnwrapper clock;
    EXPECT_EQ(clock.unwrap(0xFFFFFF00u), 0xFFFFFF00ull);
    EXPECT_EQ(clock.unwrap(0x00000100u), 0x100000100ull);
    EXPECT_EQ(clock.unwrap(0x000000F0u), 0x1000000F0ull);  // a late packet, not a wrap
}

TEST(AssemblyTest, EveryPointGetsItsOwnInterpolatedAngle) {
    RawSweep sweep;
    sweep.angles = {{0, 0.0}, {1'000'000, 1.0}, {2'000'000, 2.0}};
    sweep.samples = {{250'000, 1.0f, 2.0f, 10, 0}, {1'500'000, 1.0f, 2.0f, 10, 1}, {3'000'000, 1.0f, 2.0f, 10, 2}};
    const auto phi = interpolateAngles(sweep);
    EXPECT_NEAR(phi[0], 0.25, 1e-12);
    EXPECT_NEAR(phi[1], 1.5, 1e-12);
    EXPECT_TRUE(std::isnan(phi[2]));  // after the last angle reading
    EXPECT_EQ(assembleSweep(sweep, LidarMounting{}).size(), 2u);
}

TEST(AssemblyTest, LinesTakenWhileThePlatformAcceleratesAreDropped) {
    RawSweep sweep;
    for (int i = 0; i <= 20; ++i) {
        const double t = i * 0.1;
        const double phi = i < 5 ? 0.05 * t * t / 0.5 : 0.0025 * 10 + 0.1 * (t - 0.5);  // a ramp, then cruise
        sweep.angles.push_back({static_cast<std::uint64_t>(t * 1e6), phi});
    }
    for (std::uint32_t line = 0; line < 20; ++line)
        sweep.samples.push_back({static_cast<std::uint64_t>((line * 0.1 + 0.05) * 1e6), 1.0f, 3.0f, 50, line});
    const auto phi = interpolateAngles(sweep);
    EXPECT_TRUE(std::isnan(phi[1]));    // during the ramp
    EXPECT_FALSE(std::isnan(phi[12]));  // at cruise speed
}

class RawSweepFileTest : public ::testing::Test {
protected:
    void SetUp() override {
        // ctest runs each test case as its own process, in parallel: one file per test case.
        path_ = std::filesystem::temp_directory_path() /
                ("wltcl_raw_sweep_" +
                 std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".wraw");
        sweep_.angles = {{0, 0.0, 123}, {50'000, 0.01, 50'123}};
        for (std::uint32_t i = 0; i < 100; ++i) sweep_.samples.push_back({i * 100ull, 0.01f * i, 2.5f, 77, i / 10});
        saveRawSweep(sweep_, path_);
    }
    void TearDown() override { std::filesystem::remove(path_); }
    std::string errorOf() const {
        try {
            loadRawSweep(path_);
        } catch (const InputError& error) {
            return error.what();
        }
        return "no error";
    }
    std::filesystem::path path_;
    RawSweep sweep_;
};

TEST_F(RawSweepFileTest, RoundTrips) {
    const RawSweep back = loadRawSweep(path_);
    ASSERT_EQ(back.samples.size(), 100u);
    EXPECT_EQ(back.samples[42].timeUs, 4200u);
    EXPECT_FLOAT_EQ(back.samples[42].theta, 0.42f);
    EXPECT_EQ(back.samples[42].line, 4u);
    EXPECT_DOUBLE_EQ(back.angles[1].phi, 0.01);
    EXPECT_EQ(back.angles[1].deviceTimeUs, 50'123u);
}

TEST_F(RawSweepFileTest, VersionOneFilesWithoutPlcTimesAreStillRead) {
    // A version 1 file: the same layout with 16 bytes per angle reading (no PLC time).
    std::ifstream in(path_, std::ios::binary);
    std::vector<unsigned char> v2((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const auto crc = [](const std::vector<unsigned char>& bytes, std::size_t from) {
        const auto value = static_cast<std::uint32_t>(crc32(0L, bytes.data() + from, static_cast<uInt>(bytes.size() - from)));
        return std::vector<unsigned char>{static_cast<unsigned char>(value), static_cast<unsigned char>(value >> 8),
                                          static_cast<unsigned char>(value >> 16), static_cast<unsigned char>(value >> 24)};
    };
    std::vector<unsigned char> v1(v2.begin(), v2.begin() + 32);
    v1[8] = 1;  // version
    const auto headerCrc = crc(v1, 0);
    v1.insert(v1.end(), headerCrc.begin(), headerCrc.end());
    const std::size_t samplesEnd = 36 + 100 * 24 + 4;
    v1.insert(v1.end(), v2.begin() + 36, v2.begin() + static_cast<std::ptrdiff_t>(samplesEnd));
    const std::size_t anglesStart = v1.size();
    for (int reading = 0; reading < 2; ++reading) {
        const auto at = v2.begin() + static_cast<std::ptrdiff_t>(samplesEnd + 24 * reading);
        v1.insert(v1.end(), at, at + 16);
    }
    const auto angleCrc = crc(v1, anglesStart);
    v1.insert(v1.end(), angleCrc.begin(), angleCrc.end());
    std::ofstream(path_, std::ios::binary).write(reinterpret_cast<const char*>(v1.data()), static_cast<std::streamsize>(v1.size()));

    const RawSweep back = loadRawSweep(path_);
    ASSERT_EQ(back.angles.size(), 2u);
    EXPECT_DOUBLE_EQ(back.angles[1].phi, 0.01);
    EXPECT_EQ(back.angles[1].deviceTimeUs, 0u) << "not known in version 1";
    EXPECT_EQ(back.samples[42].line, 4u);
}

TEST_F(RawSweepFileTest, TruncatedAndCorruptFilesAreRefused) {
    std::filesystem::resize_file(path_, std::filesystem::file_size(path_) - 7);
    EXPECT_NE(errorOf().find("truncated"), std::string::npos);
    saveRawSweep(sweep_, path_);
    {
        std::fstream file(path_, std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(200);
        file.put('\x5a');
    }
    EXPECT_NE(errorOf().find("the sample section is corrupt"), std::string::npos) << errorOf();
    std::ofstream(path_) << "not a sweep";
    EXPECT_NE(errorOf().find("not a WLTCL raw sweep"), std::string::npos);
}

TEST(PlatformCalibrationTest, RecoversThePapersMountingFromZero) {
    const TriangleMesh boards = calibrationBoards(6, 41);
    const RayCaster caster(boards);
    RawScanSettings scan;
    scan.thetaStepDegrees = 0.5;  // fewer points, same geometry: keeps the test quick
    const LidarMounting truth = paperMounting();
    const RawSweep sweep = simulateRawSweep(caster, boards, scan, truth, 5);
    const CalibrationResult result = calibratePlatform({sweep}, boxesAroundBoards(boards, 6), CalibrationSettings{});
    const LidarMounting expected = fixGauge(truth), found = fixGauge(result.mounting);
    std::printf("calibration: w_x %.4f / %.4f deg, w_z %.4f / %.4f deg, t_x %.2f / %.2f mm, t_z %.2f / %.2f mm, "
                "rms %.1f -> %.1f mm, overlap %.1f -> %.1f mm, %d iterations, %zu points on board 1\n",
                found.rotation.x() / kDeg, expected.rotation.x() / kDeg, found.rotation.z() / kDeg,
                expected.rotation.z() / kDeg, found.translation.x() * 1e3, expected.translation.x() * 1e3,
                found.translation.z() * 1e3, expected.translation.z() * 1e3, result.rmsBefore * 1e3,
                result.rmsAfter * 1e3, result.overlapBefore * 1e3, result.overlapAfter * 1e3, result.iterations,
                result.boards[0].points);
    EXPECT_NEAR(found.rotation.x() / kDeg, expected.rotation.x() / kDeg, 0.05);
    EXPECT_NEAR(found.rotation.z() / kDeg, expected.rotation.z() / kDeg, 0.05);
    EXPECT_NEAR(found.translation.x() * 1e3, expected.translation.x() * 1e3, 1.0);
    EXPECT_NEAR(found.translation.z() * 1e3, expected.translation.z() * 1e3, 1.0);
    // The line-direction stage alone gets the rotation to within half a degree, before t is
    // touched; the joint stage then refines it.
    LidarMounting rotationOnly;
    rotationOnly.rotation = result.rotationStage;
    EXPECT_NEAR(fixGauge(rotationOnly).rotation.x() / kDeg, expected.rotation.x() / kDeg, 0.5);
    EXPECT_NEAR(fixGauge(rotationOnly).rotation.z() / kDeg, expected.rotation.z() / kDeg, 0.5);
    EXPECT_LT(result.rmsAfter, result.rmsBefore);
    EXPECT_LT(result.rmsAfter, 0.013);  // the 10 mm range noise
    EXPECT_LT(result.overlapAfter, 0.5 * result.overlapBefore);
    for (const double s : result.sigma) EXPECT_GT(s, 0.0);
    EXPECT_EQ(result.held, (std::vector<std::string>{"w_y", "t_y"}));
}

TEST(PlatformCalibrationTest, BoardsLyingFlatAreRefusedAsDegenerate) {
    const TriangleMesh boards = calibrationBoards(4, 42, /*lyingFlat=*/true);
    const RayCaster caster(boards);
    RawScanSettings scan;
    scan.thetaStepDegrees = 0.5;
    const RawSweep sweep = simulateRawSweep(caster, boards, scan, paperMounting(), 6);
    try {
        calibratePlatform({sweep}, boxesAroundBoards(boards, 4), CalibrationSettings{});
        FAIL();
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("degenerate"), std::string::npos) << error.what();
    }
}

TEST(PlatformCalibrationTest, TooFewBoardsOrPointsAreNamed) {
    const TriangleMesh boards = calibrationBoards(3, 43);
    const RayCaster caster(boards);
    RawScanSettings scan;
    scan.thetaStepDegrees = 0.5;
    const RawSweep sweep = simulateRawSweep(caster, boards, scan, paperMounting(), 7);
    auto regions = boxesAroundBoards(boards, 3);
    EXPECT_THROW(calibratePlatform({sweep}, {regions[0], regions[1]}, CalibrationSettings{}), InputError);
    regions[2] = SelectionRegion::box(Eigen::Vector3d(50, 50, 50), Eigen::Vector3d(51, 51, 51));
    try {
        calibratePlatform({sweep}, regions, CalibrationSettings{});
        FAIL();
    } catch (const InputError& error) {
        EXPECT_STREQ(error.what(), "board 3: 0 points in its box, at least 50 needed");
    }
}

}  // namespace
}  // namespace wltcl::core

#include "wltcl/core/calibration/board_finder.h"

namespace wltcl::core {
namespace {

TEST(BoardFinderTest, FindsEveryBoardAndTheCalibrationStillConverges) {
    const TriangleMesh boards = calibrationBoards(6, 44);
    const RayCaster caster(boards);
    RawScanSettings scan;
    scan.thetaStepDegrees = 0.5;
    const LidarMounting truth = paperMounting();
    const RawSweep sweep = simulateRawSweep(caster, boards, scan, truth, 8);
    const auto found = findCalibrationBoards(assembleSweep(sweep, LidarMounting{}));
    ASSERT_EQ(found.size(), 6u);
    const CalibrationResult result = calibratePlatform({sweep}, found, CalibrationSettings{});
    const LidarMounting expected = fixGauge(truth), estimate = fixGauge(result.mounting);
    EXPECT_NEAR(estimate.rotation.x() / kDeg, expected.rotation.x() / kDeg, 0.05);
    EXPECT_NEAR(estimate.rotation.z() / kDeg, expected.rotation.z() / kDeg, 0.05);
    EXPECT_NEAR(estimate.translation.x() * 1e3, expected.translation.x() * 1e3, 1.0);
    EXPECT_NEAR(estimate.translation.z() * 1e3, expected.translation.z() * 1e3, 1.0);
}

}  // namespace
}  // namespace wltcl::core

namespace wltcl::core {
namespace {

// A calibration file gives back the mounting it was written with (the loader once returned an
// Eigen expression that referred to a destroyed temporary).
TEST(CalibrationFileTest, RoundTripsTheMounting) {
    CalibrationResult result;
    result.mounting.rotation = Eigen::Vector3d(-1.46, 5.36, -0.45) * (M_PI / 180.0);
    result.mounting.translation = Eigen::Vector3d(14.56, -0.16, 119.67) * 1e-3;
    const auto path = std::filesystem::temp_directory_path() / "wltcl_calibration_roundtrip.json";
    writeTextAtomically(path, calibrationToJson(result, "calibration-test", "2026-12-12T00:00:00Z") + "\n");
    const CalibrationFile loaded = loadCalibration(path);
    EXPECT_EQ(loaded.id, "calibration-test");
    EXPECT_LT((loaded.mounting.translation - result.mounting.translation).norm(), 1e-9);
    EXPECT_LT((loaded.mounting.rotation - result.mounting.rotation).norm(), 1e-9);
    std::filesystem::remove(path);
}

TEST(CalibrationFileTest, AWrongFieldOrAFolderIsNamedNotACrash) {
    const auto path = std::filesystem::temp_directory_path() / "wltcl_calibration_bad.json";
    writeTextAtomically(path, R"({"format": "wltcl-calibration", "id": 5, "w_deg": [0, 0, 0], "t_mm": [0, 0, 0]})");
    try {
        loadCalibration(path);
        FAIL() << "a numeric id was accepted";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("field 'id' must be text"), std::string::npos) << error.what();
    }
    std::filesystem::remove(path);
    EXPECT_THROW(loadCalibration(std::filesystem::temp_directory_path()), InputError);
}

}  // namespace
}  // namespace wltcl::core
