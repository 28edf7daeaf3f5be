// wltcl-cli scan and wltcl-sim: a scan across processes on the real protocols, and the errors a
// script gets for bad arguments or absent devices.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include "cli_runner.h"

namespace wltcl::testing {
namespace {

using Json = nlohmann::json;

TEST(CliScanTest, ScansTheSimulatedBayInProcessAndLocatesTheTruck) {
    const auto cloud = std::filesystem::temp_directory_path() / "wltcl_scan_test.pcd";
    const CliRun run = runCli({"scan", "--simulated", "--seed", "4", "--speed", "30", "--cloud-out", cloud.string()});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    const Json document = Json::parse(run.standardOutput);
    EXPECT_EQ(document["scan"]["state"], "done");
    EXPECT_EQ(document["published"], "ok");
    EXPECT_EQ(document["result"]["status"], "ok");
    EXPECT_EQ(document["result"]["keypoints"].size(), 8u);
    // The sweep came from the site: only the angles that see the parking area, and the truck
    // still within 5 % of the truth.
    const Json& plan = document["scan"]["plan"];
    EXPECT_TRUE(plan["from_site"].get<bool>());
    EXPECT_GT(plan["start_deg"].get<double>(), 0.0) << plan.dump();
    EXPECT_LT(plan["end_deg"].get<double>(), 180.0) << plan.dump();
    EXPECT_LT(document["simulation"]["relative_error_percent"].get<double>(), 5.0);
    // The speed was given, so the plan says what spacing it buys: 1.2 deg between lines at 25 Hz.
    EXPECT_EQ(plan["density"], "speed given");
    EXPECT_NEAR(plan["line_spacing_m"].get<double>(), plan["farthest_m"].get<double>() * 1.2 * M_PI / 180.0, 1e-6);
    EXPECT_NE(plan["summary"].get<std::string>().find("at 30.0 deg/s"), std::string::npos) << plan.dump();
    EXPECT_NE(run.standardError.find("plan: sweep"), std::string::npos) << "the plan is logged";
    EXPECT_GT(document["press_to_corners_s"].get<double>(), plan["expected_s"].get<double>() * 0.8);
    // From the last line to the corners at the PLC: the cloud closed, the truck located and the
    // block written, all inside the press-to-corners time.
    EXPECT_GT(document["last_line_to_corners_ms"].get<double>(), document["scan"]["last_line_to_cloud_ms"].get<double>());
    EXPECT_LT(document["last_line_to_corners_ms"].get<double>(), 1000.0 * document["press_to_corners_s"].get<double>());
    EXPECT_NE(run.standardError.find("sweeping"), std::string::npos) << "state changes are logged";
    EXPECT_TRUE(std::filesystem::exists(cloud));
    std::filesystem::remove(cloud);
}

// Issue 14: whole scans on geometry our generator did not make. The OpenMATERIAL drop-side truck
// (../shared/realdata) parked in the simulated bay, swept by the devices, located and scored
// against its bed's corners from the upstream README (bench/data).
TEST(CliScanTest, ScansAThirdPartyMeshTruckOnTheSimulatedDevices) {
    const std::filesystem::path model =
        std::filesystem::path(WLTCL_SHARED_DATA_DIR) / "truck_mesh_openmaterial" / "truck_example.gltf";
    if (!std::filesystem::exists(model)) GTEST_SKIP() << "third-party truck model absent: " << model;
    const auto truth = std::filesystem::path(WLTCL_SOURCE_DIR) / "bench" / "data" / "openmaterial_truck_truth.json";
    // The bay of device seed 7101 at the fine density: there the side boards run on 0.5 m past the
    // bed's inner front face, under the taller cab guard, which a rule for cargo took for cargo.
    const CliRun run = runCli({"scan", "--simulated", "--seed", "7101", "--density", "fine", "--truck-mesh", model.string(),
                               "--truck-mesh-skip", "Truck_Bed_Cover_Canvas", "--truck-pose", "4,2.25,0",
                               "--truck-truth", truth.string()});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    const Json document = Json::parse(run.standardOutput);
    EXPECT_EQ(document["result"]["status"], "ok") << document["result"].dump();
    EXPECT_EQ(document["published"], "ok");
    EXPECT_NEAR(document["simulation"]["length"].get<double>(), 6.58, 1e-6);
    EXPECT_LT(document["simulation"]["relative_error_percent"].get<double>(), 5.0) << document["simulation"].dump();
}

TEST(CliScanTest, MeshTruckOptionsAreCheckedBeforeAnythingMoves) {
    CliRun run = runCli({"scan", "--simulated", "--truck-pose", "4,2,0"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("--truck-pose needs --truck-mesh"), std::string::npos) << run.standardError;
    run = runCli({"scan", "--simulated", "--truck-mesh", "/nonexistent/truck.gltf", "--truck-pose", "4,2"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("--truck-pose expects X,Y,YAW"), std::string::npos) << run.standardError;
    run = runCli({"scan", "--simulated", "--truck-mesh", "/nonexistent/truck.gltf"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("/nonexistent/truck.gltf"), std::string::npos) << run.standardError;
    const auto truth = std::filesystem::temp_directory_path() / "wltcl_mesh_truth.json";
    std::ofstream(truth) << R"({"keypoints": [[0, 0, 0], [1, 2]]})";
    run = runCli({"scan", "--simulated", "--truck-mesh", "/nonexistent/truck.gltf", "--truck-truth", truth.string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("wltcl_mesh_truth.json: field 'keypoints'"), std::string::npos) << run.standardError;
    std::filesystem::remove(truth);
}

TEST(CliScanTest, AnUnknownSweepDensityIsRefusedNamingTheChoices) {
    const CliRun run = runCli({"scan", "--simulated", "--density", "quick"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("--density expects fine or fast, not 'quick'"), std::string::npos) << run.standardError;
}

TEST(CliScanTest, ScansTheDevicesOfASeparateSimulatorProcess) {
    const auto site = std::filesystem::temp_directory_path() / "wltcl_sim_site.json";
    BackgroundProgram simulator("wltcl-sim", {"--plc-port", "0", "--lidar-destination", "127.0.0.1:23871", "--seed", "5",
                                              "--lidar-http-port", "0", "--laser-off", "--site-out", site.string()});
    const std::string ready = simulator.firstLine(30'000);
    ASSERT_FALSE(ready.empty()) << "wltcl-sim did not report its ports";
    const Json devices = Json::parse(ready);
    // The unit arrived with its laser off: the commissioning engineer switches it on first.
    const CliRun laser = runCli({"lidar", "--address", devices["lidar_http"].get<std::string>(), "--laser", "on", "--scan-frequency", "25"});
    ASSERT_EQ(laser.exitCode, 0) << laser.standardError;
    EXPECT_EQ(Json::parse(laser.standardOutput)["laser_enabled"], true);
    const CliRun run = runCli({"scan", "--plc", devices["plc"].get<std::string>(), "--lidar-port", "23871", "--site", site.string(),
                               "--speed", "30"});
    ASSERT_EQ(run.exitCode, 0) << run.standardError;
    const Json document = Json::parse(run.standardOutput);
    EXPECT_EQ(document["result"]["status"], "ok");
    EXPECT_EQ(document["scan"]["lidar"]["lost_packets"], 0);
    EXPECT_EQ(simulator.stop(), 0) << "SIGTERM stops the simulator cleanly";
    std::filesystem::remove(site);
}

// A plain scan makes the corners of the truck located before it stale: the robot reading block R
// through the PLC finds "no result" with a new sequence afterwards (hardware-interface.md 3.4).
TEST(CliScanTest, APlainScanLeavesNoEarlierCornersInThePlcBlock) {
    const auto site = std::filesystem::temp_directory_path() / ("wltcl_plain_scan_site_" + std::to_string(::getpid()) + ".json");
    BackgroundProgram simulator("wltcl-sim", {"--plc-port", "0", "--lidar-destination", "127.0.0.1:23875", "--seed", "5",
                                              "--lidar-http-port", "0", "--site-out", site.string()});
    const std::string ready = simulator.firstLine(30'000);
    ASSERT_FALSE(ready.empty()) << "wltcl-sim did not report its ports";
    const std::string plc = Json::parse(ready)["plc"].get<std::string>();
    const auto resultBlock = [&] {
        const CliRun status = runCli({"plc", "--plc", plc});
        EXPECT_EQ(status.exitCode, 0) << status.standardError;
        return status.exitCode == 0 ? Json::parse(status.standardOutput)["result_block"] : Json();
    };
    const CliRun located = runCli({"scan", "--plc", plc, "--lidar-port", "23875", "--site", site.string(), "--speed", "30"});
    ASSERT_EQ(located.exitCode, 0) << located.standardError;
    const Json before = resultBlock();
    ASSERT_EQ(before["status"], "ok") << before.dump();
    EXPECT_EQ(before["corners_mm"].size(), 8u);
    const CliRun plain = runCli({"scan", "--plc", plc, "--lidar-port", "23875", "--speed", "30"});
    ASSERT_EQ(plain.exitCode, 0) << plain.standardError;
    const Json after = resultBlock();
    EXPECT_EQ(after["status"], "no_result") << after.dump();
    EXPECT_FALSE(after.contains("corners_mm"));
    EXPECT_NE(after["sequence"], before["sequence"]);
    EXPECT_EQ(simulator.stop(), 0);
    std::filesystem::remove(site);
}

// Ctrl+C or SIGTERM mid-sweep: the CLI stops the platform before it exits, instead of leaving
// it to finish its move unattended until the PLC's watchdog trips. Whether the signal lands while
// homing or sweeping, both paths send STOP; the PLC is asked once the scan has let go of it (the
// emulator serves one client at a time).
TEST(CliScanTest, ATerminatedScanStopsThePlatform) {
    BackgroundProgram simulator("wltcl-sim", {"--plc-port", "0", "--lidar-destination", "127.0.0.1:23873", "--seed", "6",
                                              "--lidar-http-port", "0"});
    const std::string ready = simulator.firstLine(30'000);
    ASSERT_FALSE(ready.empty()) << "wltcl-sim did not report its ports";
    const std::string plc = Json::parse(ready)["plc"].get<std::string>();
    const auto output = std::filesystem::temp_directory_path() / "wltcl_cancelled_scan.json";
    std::filesystem::remove(output);
    BackgroundProgram scan("wltcl-cli", {"scan", "--plc", plc, "--lidar-port", "23873", "--speed", "7.5",
                                         "--output", output.string()});
    // Terminate it while the platform turns (homing or the 24 s sweep), not at a guessed moment.
    const auto platformSpeed = [&]() -> std::optional<double> {
        const CliRun status = runCli({"plc", "--plc", plc});
        if (status.exitCode != 0) return std::nullopt;
        return Json::parse(status.standardOutput)["speed_deg_per_s"].get<double>();
    };
    bool moving = false;
    for (int attempt = 0; attempt < 300 && !moving; ++attempt) {
        const auto speed = platformSpeed();
        moving = speed && *speed != 0.0;
        if (!moving) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    ASSERT_TRUE(moving) << "the platform never moved";
    EXPECT_EQ(scan.stop(), 1) << "a cancelled scan is a failed scan";
    std::ifstream in(output);
    ASSERT_TRUE(in) << "the scan wrote no result";
    const Json document = Json::parse(in);
    EXPECT_EQ(document["scan"]["state"], "cancelled") << document.dump();
    bool still = false;
    for (int attempt = 0; attempt < 20 && !still; ++attempt) {
        const auto speed = platformSpeed();
        ASSERT_TRUE(speed.has_value()) << "the PLC did not answer";
        still = *speed == 0.0;
        if (!still) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    EXPECT_TRUE(still) << "the platform kept moving after the scan was terminated";
    EXPECT_EQ(simulator.stop(), 0);
    std::filesystem::remove(output);
}

TEST(CliScanTest, NeedsExactlyOneSourceOfDevices) {
    const CliRun none = runCli({"scan"});
    EXPECT_EQ(none.exitCode, 2);
    EXPECT_NE(none.standardError.find("--plc ADDRESS[:PORT] or --simulated"), std::string::npos) << none.standardError;
    const CliRun both = runCli({"scan", "--simulated", "--plc", "127.0.0.1"});
    EXPECT_EQ(both.exitCode, 2);
}

TEST(CliScanTest, ABrokenBoardBoxesFileIsRefusedBeforeAnythingMoves) {
    const auto folder = std::filesystem::temp_directory_path() / ("wltcl_cli_detail_" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    std::ofstream(folder / "boxes.json") << R"({"boxes": [[1, 2, 3]]})";
    auto run = runCli({"scan", "--simulated", "--empty-bay", "--detail-boards", (folder / "boxes.json").string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("boxes.json: boxes[0] must be [x0, y0, z0, x1, y1, z1]"), std::string::npos)
        << run.standardError;
    EXPECT_EQ(run.standardError.find("sweeping"), std::string::npos) << "the platform moved: " << run.standardError;
    std::ofstream(folder / "around.json") << R"({"boxes": [[-1, -1, -1, 1, 1, 1]]})";  // around the scanner
    run = runCli({"scan", "--simulated", "--empty-bay", "--detail-boards", (folder / "around.json").string()});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("holds the scanner itself"), std::string::npos) << run.standardError;
    std::filesystem::remove_all(folder);
}

TEST(CliScanTest, RejectsASweepThatEndsBeforeItStarts) {
    const CliRun run = runCli({"scan", "--simulated", "--start", "90", "--end", "10"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("--end must be above --start"), std::string::npos) << run.standardError;
}

TEST(CliScanTest, AnUnreachablePlcIsADeviceFailure) {
    const CliRun run = runCli({"scan", "--plc", "127.0.0.1:1", "--lidar-port", "0"});
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_NE(run.standardError.find("127.0.0.1:1"), std::string::npos) << run.standardError;
}

TEST(CliScanTest, TheLidarCommandRefusesValuesAndReportsAnAbsentSensor) {
    const CliRun frequency = runCli({"lidar", "--address", "127.0.0.1:1", "--scan-frequency", "15"});
    EXPECT_EQ(frequency.exitCode, 2);
    EXPECT_NE(frequency.standardError.find("10, 20, 25 or 30"), std::string::npos) << frequency.standardError;
    const CliRun absent = runCli({"lidar", "--address", "127.0.0.1:1"});
    EXPECT_EQ(absent.exitCode, 1);
    EXPECT_NE(absent.standardError.find("/api/v1/sensor/overview"), std::string::npos) << absent.standardError;
}

TEST(CliScanTest, TheSimulatorRejectsABadDestination) {
    const CliRun run = runProgram("wltcl-sim", {"--lidar-destination", "nowhere"});
    EXPECT_EQ(run.exitCode, 2);
    EXPECT_NE(run.standardError.find("--lidar-destination expects <IPv4>:<port>"), std::string::npos) << run.standardError;
}

}  // namespace
}  // namespace wltcl::testing
