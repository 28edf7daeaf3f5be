// wltcl-cli plc against the simulated PLC on loopback: what an integrator scripts at commissioning.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>

#include "cli_runner.h"
#include "wltcl/hardware/plc/plc_client.h"
#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/publishing/register_codec.h"

namespace wltcl {
namespace {

using testing::runCli;

bool hasState(const nlohmann::json& status, const std::string& name) {
    const auto& state = status.at("state");
    return std::find(state.begin(), state.end(), name) != state.end();
}

TEST(CliPlcTest, ReadsTheStatusAndSendsACommand) {
    hardware::PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    const std::string address = "127.0.0.1:" + std::to_string(plc.port());

    const auto before = runCli({"plc", "--plc", address});
    ASSERT_EQ(before.exitCode, 0) << before.standardError;
    const auto status = nlohmann::json::parse(before.standardOutput);
    EXPECT_EQ(status.at("protocol_version"), 0x0100);
    EXPECT_TRUE(hasState(status, "ready"));
    EXPECT_FALSE(hasState(status, "enabled"));
    EXPECT_FALSE(status.at("ready_for_sweep").get<bool>());
    EXPECT_NEAR(status.at("angle_deg").get<double>(), 12.345, 1e-9);

    const auto enabled = runCli({"plc", "--plc", address, "--send", "enable"});
    ASSERT_EQ(enabled.exitCode, 0) << enabled.standardError;
    EXPECT_TRUE(hasState(nlohmann::json::parse(enabled.standardOutput), "enabled"));

    // A second run continues the command sequence: its command is executed, not ignored.
    const auto disabled = runCli({"plc", "--plc", address, "--send", "disable"});
    ASSERT_EQ(disabled.exitCode, 0) << disabled.standardError;
    EXPECT_FALSE(hasState(nlohmann::json::parse(disabled.standardOutput), "enabled"));
}

// The integrator checks what the robot would load by: block R decoded as the robot reads it.
TEST(CliPlcTest, ShowsTheResultBlockTheRobotReads) {
    hardware::PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    const std::string address = "127.0.0.1:" + std::to_string(plc.port());
    const auto fresh = runCli({"plc", "--plc", address});
    ASSERT_EQ(fresh.exitCode, 0) << fresh.standardError;
    const auto empty = nlohmann::json::parse(fresh.standardOutput).at("result_block");
    EXPECT_EQ(empty.at("status"), "no_result");
    EXPECT_FALSE(empty.contains("corners_mm"));

    hardware::PlcClient::Settings settings;
    settings.port = plc.port();
    hardware::PlcClient writer(settings);
    ASSERT_TRUE(writer.connect());
    hardware::ResultBlock block{};
    block[0] = 7;
    block[1] = static_cast<std::uint16_t>(hardware::ResultStatus::Ok);
    block[5] = 1234;
    for (std::size_t value = 0; value < 24; ++value) {
        const auto words = hardware::packFloat(1000.0f + static_cast<float>(value), hardware::WordOrder::HighWordFirst);
        block[6 + 2 * value] = words.first;
        block[7 + 2 * value] = words.second;
    }
    ASSERT_TRUE(writer.writeResultBlock(block));
    const auto written = runCli({"plc", "--plc", address});
    ASSERT_EQ(written.exitCode, 0) << written.standardError;
    const auto result = nlohmann::json::parse(written.standardOutput).at("result_block");
    EXPECT_EQ(result.at("sequence"), 7);
    EXPECT_EQ(result.at("status"), "ok");
    EXPECT_EQ(result.at("scan_id"), 1234);
    ASSERT_EQ(result.at("corners_mm").size(), 8u);
    EXPECT_DOUBLE_EQ(result["corners_mm"][0][0].get<double>(), 1000.0);  // K1 x
    EXPECT_DOUBLE_EQ(result["corners_mm"][7][2].get<double>(), 1023.0);  // K8 z
}

TEST(CliPlcTest, ARefusedCommandFailsWithTheReason) {
    hardware::PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    const auto home = runCli({"plc", "--plc", "127.0.0.1:" + std::to_string(plc.port()), "--send", "home"});
    EXPECT_EQ(home.exitCode, 1);
    EXPECT_NE(home.standardError.find("not ready"), std::string::npos) << home.standardError;
}

TEST(CliPlcTest, BadArgumentsAndAnAbsentPlcAreTold) {
    const auto badAddress = runCli({"plc", "--plc", "plc.local"});
    EXPECT_EQ(badAddress.exitCode, 2);
    EXPECT_NE(badAddress.standardError.find("plc.local"), std::string::npos);
    const auto badCommand = runCli({"plc", "--plc", "127.0.0.1", "--send", "jump"});
    EXPECT_EQ(badCommand.exitCode, 2);
    EXPECT_NE(badCommand.standardError.find("jump"), std::string::npos);

    int port = 0;
    {
        hardware::PlcEmulator plc;
        ASSERT_TRUE(plc.start());
        port = plc.port();
    }
    const auto absent = runCli({"plc", "--plc", "127.0.0.1:" + std::to_string(port)});
    EXPECT_EQ(absent.exitCode, 1);
    EXPECT_NE(absent.standardError.find("refused"), std::string::npos) << absent.standardError;
}

}  // namespace
}  // namespace wltcl
