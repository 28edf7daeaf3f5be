#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "cli_runner.h"
#include "wltcl/core/io/cloud_io.h"

namespace wltcl::testing {
namespace {

TEST(CliTest, VersionPrintsTheProjectVersion) {
    const auto run = runCli({"--version"});
    EXPECT_EQ(run.exitCode, 0);
    EXPECT_NE(run.standardOutput.find("wltcl-cli 0.1.0"), std::string::npos);
}

TEST(CliTest, UnknownCommandIsBadInputWithOneLine) {
    const auto run = runCli({"teleport"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_EQ(run.standardError, "wltcl-cli: unknown command 'teleport' (see wltcl-cli --help)\n");
}

TEST(CliTest, MissingRequiredOptionIsNamed) {
    const auto run = runCli({"info"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("--cloud"), std::string::npos);
}

TEST(CliTest, InfoDescribesACloudAsJson) {
    core::Cloud cloud;
    for (int i = 0; i < 10; ++i) {
        core::Point point;
        point.x = static_cast<float>(i);
        point.y = 1.0f;
        point.z = -2.0f;
        point.intensity = 7.0f;
        cloud.push_back(point);
    }
    const auto path = std::filesystem::temp_directory_path() / "wltcl_cli_info.pcd";
    core::saveCloud(cloud, path);
    const auto run = runCli({"info", "--cloud", path.string()});
    std::filesystem::remove(path);
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    const auto info = nlohmann::json::parse(run.standardOutput);
    EXPECT_EQ(info["points"], 10);
    EXPECT_EQ(info["has_intensity"], true);
    EXPECT_FLOAT_EQ(info["bounds"]["max"][0].get<float>(), 9.0f);
}

// An --out naming a file (a typo, a reused path) is named, and the file is left as it was.
TEST(CliTest, AnOutputFolderThatIsAFileIsNamedAndLeftAlone) {
    const auto path = std::filesystem::temp_directory_path() / "wltcl_cli_out_is_a_file.json";
    std::ofstream(path) << "{\"keep\": true}\n";
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"simulate-calibration", "--out", path.string()},
          std::vector<std::string>{"dataset", "--out", path.string(), "--count", "1"}}) {
        const auto run = runCli(command);
        EXPECT_EQ(run.exitCode, 2) << command.front();
        EXPECT_NE(run.standardError.find("--out " + path.string() + ": is a file"), std::string::npos)
            << run.standardError;
    }
    std::ifstream in(path);
    const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::filesystem::remove(path);
    EXPECT_EQ(content, "{\"keep\": true}\n");
}

TEST(CliTest, CorruptCloudIsBadInputNamingTheFile) {
    const auto path = std::filesystem::temp_directory_path() / "wltcl_cli_corrupt.pcd";
    std::ofstream(path) << "VERSION .7\nFIELDS x y z\nnonsense\n";
    const auto run = runCli({"info", "--cloud", path.string()});
    std::filesystem::remove(path);
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("wltcl_cli_corrupt.pcd"), std::string::npos);
}

// A folder where a raw sweep was asked for (a path completed one level short) is named.
TEST(CliTest, AFolderGivenAsARawSweepIsNamed) {
    const auto folder = std::filesystem::temp_directory_path();
    const auto run = runCli({"calibrate", "--raw", folder.string(), "--auto-boards"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find(folder.string() + ": is a folder, not a raw sweep"), std::string::npos)
        << run.standardError;
}

// NaN, infinity and numbers out of range never reach a sweep or a fit: the option is named with
// what it expects.
TEST(CliTest, NumbersThatAreNotFiniteOrOutOfRangeAreRefusedNamingTheOption) {
    core::Cloud cloud;
    for (int i = 0; i < 10; ++i) {
        core::Point point;
        point.x = static_cast<float>(i);
        cloud.push_back(point);
    }
    const auto path = std::filesystem::temp_directory_path() / "wltcl_cli_numbers.pcd";
    core::saveCloud(cloud, path);
    const std::string box = "0,0,0,1,1,1";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"site", "--cloud", path.string(), "--radius", "nan", "--reflector-box", box, "--reflector-box", box,
          "--reflector-box", box, "--reflector-box", box, "--output", "unused.json"},
         "--radius expects a finite number, not 'nan'"},
        {{"site", "--cloud", path.string(), "--radius", "0.2", "--reflector-box", "0,0,0,inf,1,1", "--reflector-box",
          box, "--reflector-box", box, "--reflector-box", box, "--output", "unused.json"},
         "--reflector-box 1 ('0,0,0,inf,1,1'): expected six numbers"},
        {{"dataset", "--out", "unused", "--count", "1", "--line-step", "nan"},
         "--line-step expects a number from 0.05 to 5, not 'nan'"},
        {{"scan", "--simulated", "--speed", "200"}, "--speed expects a number from 0.5 to 90, not '200'"},
    };
    for (const auto& [arguments, message] : cases) {
        const auto run = runCli(arguments);
        EXPECT_EQ(run.exitCode, 2) << arguments.front() << ": " << run.standardError;
        EXPECT_NE(run.standardError.find(message), std::string::npos) << run.standardError;
    }
    std::filesystem::remove(path);
    EXPECT_FALSE(std::filesystem::exists("unused.json"));
}

}  // namespace
}  // namespace wltcl::testing
