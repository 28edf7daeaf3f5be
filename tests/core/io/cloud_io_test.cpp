#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"

namespace wltcl::core {
namespace {

class CloudIoTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() /
                  ("wltcl_cloud_io_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::create_directories(folder_);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    std::filesystem::path writeText(const std::string& name, const std::string& text) {
        const auto path = folder_ / name;
        std::ofstream(path) << text;
        return path;
    }

    std::filesystem::path folder_;
};

std::string messageOf(const std::filesystem::path& path) {
    try {
        loadCloud(path);
    } catch (const InputError& error) {
        return error.what();
    }
    return "no error";
}

TEST_F(CloudIoTest, SavedCloudReadsBackWithIntensity) {
    Cloud cloud;
    for (int i = 0; i < 100; ++i) {
        Point point;
        point.x = 0.1f * i;
        point.y = -0.2f * i;
        point.z = 3.3f;
        point.intensity = static_cast<float>(i);
        cloud.push_back(point);
    }
    const auto path = folder_ / "scan.pcd";
    saveCloud(cloud, path);
    const auto loaded = loadCloud(path);
    ASSERT_EQ(loaded.cloud->size(), 100u);
    EXPECT_TRUE(loaded.hasIntensity);
    EXPECT_FLOAT_EQ((*loaded.cloud)[42].x, 4.2f);
    EXPECT_FLOAT_EQ((*loaded.cloud)[42].intensity, 42.0f);
    // Atomic writes leave no temporary files behind.
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder_),
                            std::filesystem::directory_iterator{}),
              1);
}

TEST_F(CloudIoTest, AsciiPlyWithoutIntensityLoadsWithZeroIntensity) {
    const auto path = writeText("cloud.ply",
                                "ply\nformat ascii 1.0\nelement vertex 2\n"
                                "property float x\nproperty float y\nproperty float z\n"
                                "end_header\n1 2 3\n4 5 6\n");
    const auto loaded = loadCloud(path);
    ASSERT_EQ(loaded.cloud->size(), 2u);
    EXPECT_FALSE(loaded.hasIntensity);
    EXPECT_FLOAT_EQ((*loaded.cloud)[1].z, 6.0f);
    EXPECT_FLOAT_EQ((*loaded.cloud)[1].intensity, 0.0f);
}

TEST_F(CloudIoTest, MissingFileIsNamed) {
    EXPECT_NE(messageOf(folder_ / "absent.pcd").find("absent.pcd: no such file"),
              std::string::npos);
}

TEST_F(CloudIoTest, EmptyFileIsRejected) {
    const auto path = writeText("empty.pcd", "");
    EXPECT_NE(messageOf(path).find("the file is empty"), std::string::npos);
}

TEST_F(CloudIoTest, GarbageIsRejectedAsCorrupt) {
    const auto path = writeText("garbage.pcd", "this is not a point cloud\n\x01\x02\x03");
    EXPECT_NE(messageOf(path).find("line 1: 'this' is not a PCD keyword"), std::string::npos);
}

TEST_F(CloudIoTest, TruncatedBinaryDataIsRejected) {
    const auto path = writeText("truncated.pcd",
                                "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\nabc");
    EXPECT_NE(messageOf(path).find("truncated.pcd"), std::string::npos);
}

TEST_F(CloudIoTest, CloudWithoutZIsRejectedNamingTheField) {
    const auto path = writeText("flat.pcd",
                                "VERSION .7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\n"
                                "WIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n1 2\n");
    EXPECT_NE(messageOf(path).find("no 'z' field"), std::string::npos);
}

TEST_F(CloudIoTest, UnknownExtensionIsRejected) {
    const auto path = writeText("cloud.xyz", "1 2 3\n");
    EXPECT_NE(messageOf(path).find("unknown cloud format '.xyz'"), std::string::npos);
}

}  // namespace
}  // namespace wltcl::core

namespace wltcl::core {
namespace {

class MalformedCloudTest : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

// Each file once crashed or confused a reader; each must give a specific message instead.
TEST_P(MalformedCloudTest, IsRejectedWithASpecificMessage) {
    const auto& [text, expected] = GetParam();
    const auto path = std::filesystem::temp_directory_path() /
                      ("wltcl_malformed_" + std::to_string(std::hash<std::string>{}(text)) +
                       (std::string(text).rfind("ply", 0) == 0 ? ".ply" : ".pcd"));
    std::ofstream(path, std::ios::binary) << text;
    std::string message = "no error";
    try {
        loadCloud(path);
    } catch (const InputError& error) {
        message = error.what();
    }
    std::filesystem::remove(path);
    EXPECT_NE(message.find(expected), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    Files, MalformedCloudTest,
    ::testing::Values(
        std::make_pair("FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n",
                       "same number of entries"),
        std::make_pair("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 1\nPOINTS 5\n"
                       "DATA binary\n",
                       "POINTS (5) must equal WIDTH x HEIGHT"),
        std::make_pair("FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n",
                       "SIZE of field 'z'"),
        std::make_pair("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH -3\nPOINTS 1\nDATA ascii\n",
                       "WIDTH must be a non-negative integer"),
        std::make_pair("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 4\nPOINTS 4\n"
                       "DATA binary_compressed\n\x10\x00",
                       "compressed data is truncated"),
        std::make_pair("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA zip\n",
                       "DATA must be ascii, binary or binary_compressed"),
        std::make_pair("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\n", "no DATA line"),
        std::make_pair("ply\nformat binary_little_endian 1.0\nelement vertex 1000\n"
                       "property float x\nproperty float y\nproperty float z\nend_header\nabc",
                       "PLY data is truncated"),
        std::make_pair("ply\ngarbage here\n", "ply"),
        // Headers that declare far more than the file holds once took 1.2 GB and 11.5 GB.
        std::make_pair("FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 100000000\nPOINTS 100000000\nDATA ascii\n1 2 3\n",
                       "ascii data is truncated"),
        std::make_pair("ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                       "property float z\nend_header\n1 2 3\n",
                       "PLY data is truncated")));

}  // namespace
}  // namespace wltcl::core
