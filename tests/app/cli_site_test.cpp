// The commissioning path end to end through the CLI: an empty-bay sweep and four boxes give the
// site file; a truck scene in the platform frame is then located through it.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cli_runner.h"

namespace wltcl::testing {
namespace {

class CliSiteTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = std::filesystem::temp_directory_path() / ("wltcl_cli_site_" + std::to_string(::getpid()));
        std::filesystem::remove_all(folder_);
        const auto run = runCli({"dataset", "--out", folder_.string(), "--count", "1", "--seed", "5010", "--scenes"});
        ASSERT_EQ(run.exitCode, 0) << run.standardError;
        std::ifstream in(folder_ / "scenes" / "yard.json");
        yard_ = nlohmann::json::parse(in);
    }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    // Boxes of +-0.5 m around the true centres, P1..P4, as an operator would draw them.
    std::vector<std::string> boxArguments(bool clockwise = false) const {
        std::vector<std::string> arguments;
        for (int i = 0; i < 4; ++i) {
            const int board = clockwise && (i == 1 || i == 3) ? 4 - i : i;
            const auto& c = yard_["reflector_centres_platform"][board];
            char text[200];
            std::snprintf(text, sizeof text, "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f", c[0].get<double>() - 0.5,
                          c[1].get<double>() - 0.5, c[2].get<double>() - 0.5, c[0].get<double>() + 0.5,
                          c[1].get<double>() + 0.5, c[2].get<double>() + 0.5);
            arguments.push_back("--reflector-box");
            arguments.push_back(text);
        }
        return arguments;
    }

    CliRun site(const std::vector<std::string>& extra) const {
        std::vector<std::string> arguments{"site", "--cloud", (folder_ / "scenes" / "yard_empty.pcd").string()};
        arguments.insert(arguments.end(), extra.begin(), extra.end());
        return runCli(arguments);
    }

    std::filesystem::path folder_;
    nlohmann::json yard_;
};

TEST_F(CliSiteTest, SiteFileRecoversTheBayAndLocateUsesIt) {
    auto arguments = boxArguments();
    arguments.push_back("--output");
    arguments.push_back((folder_ / "site.json").string());
    const auto made = site(arguments);
    ASSERT_EQ(made.exitCode, 0) << made.standardError;
    // The report says per board what its centre rests on and how sure it is.
    const auto report = nlohmann::json::parse(made.standardOutput);
    ASSERT_EQ(report["boards"].size(), 4u);
    for (const auto& board : report["boards"]) {
        EXPECT_GT(board["points"].get<int>(), 30);
        EXPECT_GT(board["sigma_m"].get<double>(), 0.0);
        EXPECT_LT(board["sigma_m"].get<double>(), 0.01);
    }
    EXPECT_LE(report["parking_area"]["diagonal_difference_m"].get<double>(),
              report["parking_area"]["diagonal_allowance_m"].get<double>());

    std::ifstream in(folder_ / "site.json");
    const auto written = nlohmann::json::parse(in);
    EXPECT_NEAR(written["parking_area"]["length"].get<double>(), 16.0, 0.03);
    EXPECT_NEAR(written["parking_area"]["width"].get<double>(), 4.5, 0.03);
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(written["T_world_from_platform"][r][c].get<double>(),
                        yard_["T_world_from_platform"][r][c].get<double>(), 0.02);

    const auto located = runCli({"locate", "--site", (folder_ / "site.json").string(), "--cloud",
                                 (folder_ / "scenes" / "truck_0000_scene.pcd").string()});
    ASSERT_EQ(located.exitCode, 0) << located.standardError;
    const auto result = nlohmann::json::parse(located.standardOutput);
    std::ifstream truthFile(folder_ / "truck_0000.json");
    const auto truth = nlohmann::json::parse(truthFile);
    double sum = 0.0;
    for (int i = 0; i < 8; ++i) {
        double squares = 0.0;
        for (int k = 0; k < 3; ++k)
            squares += std::pow(result["keypoints"][i][k].get<double>() - truth["keypoints"][i][k].get<double>(), 2);
        sum += std::sqrt(squares);
    }
    const double size = (truth["length"].get<double>() + truth["width"].get<double>() + truth["height"].get<double>()) / 3;
    EXPECT_LT(sum / 8.0, 0.05 * size);
}

TEST_F(CliSiteTest, ClockwiseBoxesAreRefused) {
    const auto run = site(boxArguments(/*clockwise=*/true));
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("boards given in the wrong order"), std::string::npos) << run.standardError;
}

TEST_F(CliSiteTest, ABoxWithoutABoardNamesIt) {
    auto arguments = boxArguments();
    arguments[5] = "1,1,-50,2,2,-49";  // P3's box, far below the ground
    const auto run = site(arguments);
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.standardError, "wltcl-cli: board P3: no points inside its selection\n");
}

TEST_F(CliSiteTest, ThreeBoxesAreNotEnough) {
    auto arguments = boxArguments();
    arguments.resize(6);
    const auto run = site(arguments);
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("must be given 4 times"), std::string::npos);
}

}  // namespace
}  // namespace wltcl::testing

namespace wltcl::testing {
namespace {

TEST(CliCalibrateTest, SimulatedBoardsGiveThePapersMountingAndAReport) {
    const auto folder = std::filesystem::temp_directory_path() / ("wltcl_cli_calibrate_" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder);
    auto run = runCli({"simulate-calibration", "--out", folder.string(), "--boards", "6", "--seed", "9"});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    const auto output = folder / "calibration.json";
    run = runCli({"calibrate", "--raw", (folder / "sweep.wraw").string(), "--boards", (folder / "boxes.json").string(),
                  "--output", output.string()});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    std::ifstream in(output), truthFile(folder / "truth.json");
    const auto calibration = nlohmann::json::parse(in), truth = nlohmann::json::parse(truthFile);
    EXPECT_NEAR(calibration["w_deg"][0].get<double>(), truth["gauge_fixed_w_deg"][0].get<double>(), 0.05);
    EXPECT_NEAR(calibration["w_deg"][2].get<double>(), truth["gauge_fixed_w_deg"][2].get<double>(), 0.05);
    EXPECT_NEAR(calibration["t_mm"][0].get<double>(), truth["gauge_fixed_t_mm"][0].get<double>(), 1.0);
    EXPECT_NEAR(calibration["t_mm"][2].get<double>(), truth["gauge_fixed_t_mm"][2].get<double>(), 1.0);
    EXPECT_EQ(calibration["held_not_estimated"], nlohmann::json({"w_y", "t_y"}));
    EXPECT_LT(calibration["report"]["rms_after_m"].get<double>(), calibration["report"]["rms_before_m"].get<double>());

    // The calibration re-applied offline: the assembled cloud is written as PCD.
    run = runCli({"assemble", "--raw", (folder / "sweep.wraw").string(), "--calibration", output.string(), "--output",
                  (folder / "cloud.pcd").string()});
    EXPECT_EQ(run.exitCode, 0) << run.standardError;
    EXPECT_GT(nlohmann::json::parse(run.standardOutput)["points"].get<int>(), 10000);  // the boards' returns
    std::ofstream(folder / "not_a_calibration.json") << "{}";
    run = runCli({"assemble", "--raw", (folder / "sweep.wraw").string(), "--calibration",
                  (folder / "not_a_calibration.json").string(), "--output", (folder / "x.pcd").string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("not a WLTCL calibration file"), std::string::npos);

    // A second run keeps the first file as .previous.
    run = runCli({"calibrate", "--raw", (folder / "sweep.wraw").string(), "--boards", (folder / "boxes.json").string(),
                  "--output", output.string()});
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_TRUE(std::filesystem::exists(folder / "calibration.json.previous"));

    std::ofstream(folder / "bad.json") << R"({"boxes": [[1, 2, 3]]})";
    run = runCli({"calibrate", "--raw", (folder / "sweep.wraw").string(), "--boards", (folder / "bad.json").string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("boxes[0] must be [x0, y0, z0, x1, y1, z1]"), std::string::npos);
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace wltcl::testing
