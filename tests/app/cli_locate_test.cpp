#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "cli_runner.h"
#include "wltcl/core/io/cloud_io.h"

namespace wltcl::testing {
namespace {

class CliLocateTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        // Per process: ctest runs each test of this suite in its own process, in parallel.
        folder() = std::filesystem::temp_directory_path() / ("wltcl_cli_locate_" + std::to_string(::getpid()));
        std::filesystem::remove_all(folder());
        const auto run = runCli({"dataset", "--out", folder().string(), "--count", "3", "--seed", "5008"});
        ASSERT_EQ(run.exitCode, 0) << run.standardError;
    }
    static void TearDownTestSuite() { std::filesystem::remove_all(folder()); }
    static std::filesystem::path& folder() {
        static std::filesystem::path path;
        return path;
    }
    // Outside the dataset folder, which eval reads whole.
    static std::filesystem::path scratch(const std::string& name) {
        std::filesystem::create_directories(folder() / "scratch");
        return folder() / "scratch" / name;
    }
    static std::string truck(int i) { return (folder() / ("truck_000" + std::to_string(i) + ".pcd")).string(); }
};

TEST_F(CliLocateTest, LocatesATruckAndKeepsTheJsonContract) {
    const auto run = runCli({"locate", "--cloud", truck(0)});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    const auto result = nlohmann::json::parse(run.standardOutput);
    EXPECT_EQ(result["status"], "ok");
    EXPECT_EQ(result["frame"], "world");
    ASSERT_EQ(result["keypoints"].size(), 8u);
    EXPECT_EQ(result["keypoints"][0].size(), 3u);
    EXPECT_EQ(result["keypoint_labels"][0], "front-left-bottom");
    EXPECT_EQ(result["keypoint_labels"][7], "rear-left-top");
    EXPECT_EQ(result["lines"].size(), 4u);
    for (const char* key : {"centre", "length", "width", "height", "yaw_deg", "volume"})
        EXPECT_TRUE(result["loadable_region"].contains(key)) << key;
    EXPECT_GT(result["timing_ms"]["total"].get<double>(), 0.0);
    EXPECT_GT(result["points_in"].get<int>(), 1000);
    EXPECT_EQ(result["body_type"], "fence");
}

TEST_F(CliLocateTest, WritesTheResultFileWhenAsked) {
    const auto output = scratch("result.json");
    const auto run = runCli({"locate", "--cloud", truck(1), "--output", output.string()});
    EXPECT_EQ(run.exitCode, 0) << run.standardError;
    EXPECT_TRUE(run.standardOutput.empty());
    std::ifstream in(output);
    EXPECT_EQ(nlohmann::json::parse(in)["status"], "ok");
}

TEST_F(CliLocateTest, NoCompartmentExitsWithThree) {
    // A flat square of ground-level points: processed, but nothing to locate.
    const auto path = scratch("slab.ply");
    std::ofstream out(path);
    out << "ply\nformat ascii 1.0\nelement vertex 2601\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n";
    for (int i = 0; i <= 50; ++i)
        for (int j = 0; j <= 50; ++j) out << i * 0.05 << ' ' << j * 0.05 << " 0.5\n";
    out.close();
    const auto run = runCli({"locate", "--cloud", path.string()});
    EXPECT_EQ(run.exitCode, 3) << run.standardError;
    const auto result = nlohmann::json::parse(run.standardOutput);
    EXPECT_EQ(result["status"], "failed");
    EXPECT_FALSE(result["reason"].get<std::string>().empty());
    EXPECT_TRUE(result["keypoints"].empty());
}

TEST_F(CliLocateTest, BadInputExitsWithTwoAndOneLineNamingTheFile) {
    const auto params = scratch("params.json");
    std::ofstream(params) << R"({"neighbours": 2})";
    auto run = runCli({"locate", "--cloud", truck(0), "--params", params.string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.standardError, "wltcl-cli: " + params.string() +
                                     ": parameter 'neighbours': expected an integer in [8, 100], got 2\n");

    run = runCli({"locate", "--cloud", (folder() / "missing.pcd").string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("missing.pcd: no such file"), std::string::npos);

    const auto tiny = scratch("tiny.ply");
    std::ofstream(tiny) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                           "property float z\nend_header\n1 2 3\n";
    run = runCli({"locate", "--cloud", tiny.string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("tiny.ply: the cloud has 1 usable points"), std::string::npos);
    EXPECT_EQ(std::count(run.standardError.begin(), run.standardError.end(), '\n'), 1);
}

TEST_F(CliLocateTest, TakesTheScannersPlaceAndRefusesOneThatIsNotThreeNumbers) {
    // Where the dataset's truth says the scanner stood.
    std::ifstream truth((folder() / "truck_0000.json").string());
    const auto position = nlohmann::json::parse(truth)["scanner"]["position"];
    const std::string scanner = std::to_string(position[0].get<double>()) + "," +
                                std::to_string(position[1].get<double>()) + "," +
                                std::to_string(position[2].get<double>());
    auto run = runCli({"locate", "--cloud", truck(0), "--scanner", scanner});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    EXPECT_EQ(nlohmann::json::parse(run.standardOutput)["status"], "ok");

    run = runCli({"locate", "--cloud", truck(0), "--scanner", "1.5,two,3.3"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.standardError, "wltcl-cli: --scanner: expected three numbers x,y,z in metres, got '1.5,two,3.3'\n");
}

TEST_F(CliLocateTest, EvalPrintsThePapersTable) {
    const auto run = runCli({"eval", "--data", folder().string()});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    EXPECT_NE(run.standardOutput.find("| size | trucks | ADD 5 % | ADD 7 % | ADD 10 %"), std::string::npos);
    EXPECT_NE(run.standardOutput.find("| all | 3 | 1.00 |"), std::string::npos) << run.standardOutput;
    const auto ablation = runCli({"eval", "--data", folder().string(), "--no-optimize"});
    EXPECT_EQ(ablation.exitCode, 0);
}

// A wide truck stands in a bay of its own, scanned from a place and heading of its own: its
// scene comes in its own platform frame, with its own yard file, and the two put the truck
// where its truth says.
TEST_F(CliLocateTest, WideScenesComeInTheirOwnPlatformFrameWithTheirOwnYard) {
    const auto out = scratch("wide");
    const auto run = runCli({"dataset", "--out", out.string(), "--count", "1", "--seed", "5011", "--population",
                             "wide", "--scenes"});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    std::ifstream truthFile((out / "truck_0000.json").string());
    const auto truth = nlohmann::json::parse(truthFile);
    std::ifstream yardFile((out / "scenes" / "truck_0000_yard.json").string());
    ASSERT_TRUE(yardFile.good());
    const auto yard = nlohmann::json::parse(yardFile);
    Eigen::Matrix4d worldFromPlatform;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) worldFromPlatform(r, c) = yard["T_world_from_platform"][r][c].get<double>();
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(worldFromPlatform(i, 3), truth["scanner"]["position"][i].get<double>(), 1e-9);

    Eigen::Vector3d low = Eigen::Vector3d::Constant(1e9), high = Eigen::Vector3d::Constant(-1e9);
    for (const auto& corner : truth["keypoints"])
        for (int i = 0; i < 3; ++i) {
            low[i] = std::min(low[i], corner[i].get<double>());
            high[i] = std::max(high[i], corner[i].get<double>());
        }
    const auto scene = core::loadCloud(out / "scenes" / "truck_0000_scene.pcd");
    std::size_t onTheTruck = 0;
    for (const auto& p : scene.cloud->points) {
        const Eigen::Vector3d world = (worldFromPlatform * Eigen::Vector4d(p.x, p.y, p.z, 1.0)).head<3>();
        onTheTruck += (world.array() >= low.array() - 0.1).all() && (world.array() <= high.array() + 0.1).all();
    }
    EXPECT_GT(onTheTruck, 1000u);
    EXPECT_FALSE(std::filesystem::exists(out / "scenes" / "yard.json"));
}

TEST_F(CliLocateTest, DatasetRefusesAnUnknownVariant) {
    const auto run = runCli({"dataset", "--out", (folder() / "x").string(), "--variant", "bus"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("unknown variant 'bus'"), std::string::npos);
}

}  // namespace
}  // namespace wltcl::testing
