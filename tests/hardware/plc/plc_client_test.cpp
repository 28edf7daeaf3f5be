// The PC's PLC client against the simulated S7-1200 on loopback.
#include <gtest/gtest.h>

#include <modbus.h>

#include <cerrno>
#include <functional>
#include <thread>

#include "wltcl/hardware/modbus/register_server.h"
#include "wltcl/hardware/plc/plc_client.h"
#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/publishing/result_server.h"

namespace wltcl::hardware {
namespace {

using namespace plc;

PlcClient::Settings settingsFor(int port) {
    PlcClient::Settings settings;
    settings.port = port;
    return settings;
}

bool pollUntil(PlcClient& client, const std::function<bool(const PlcStatus&)>& condition) {
    for (int i = 0; i < 500; ++i) {  // 10 s at most
        const auto status = client.poll();
        if (status && condition(*status)) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
}

TEST(PlcClientTest, SequenceWrapsPastZero) {
    EXPECT_EQ(nextCommandSequence(1), 2);
    EXPECT_EQ(nextCommandSequence(65535), 1);
    EXPECT_EQ(nextCommandSequence(0), 1);
}

TEST(PlcClientTest, ModbusErrorsSplitIntoLinkAndProtocol) {
    EXPECT_EQ(classifyModbusErrno(ECONNREFUSED), PlcErrorKind::Link);
    EXPECT_EQ(classifyModbusErrno(ETIMEDOUT), PlcErrorKind::Link);
    EXPECT_EQ(classifyModbusErrno(EMBBADDATA), PlcErrorKind::Link);
    EXPECT_EQ(classifyModbusErrno(EMBXILADD), PlcErrorKind::Protocol);
    EXPECT_EQ(classifyModbusErrno(EMBXSBUSY), PlcErrorKind::Protocol);
}

TEST(PlcClientTest, BackoffDoublesToATwoSecondCap) {
    ReconnectBackoff backoff;
    std::vector<long> delays;
    for (int i = 0; i < 7; ++i) delays.push_back(static_cast<long>(backoff.next().count()));
    EXPECT_EQ(delays, (std::vector<long>{200, 400, 800, 1600, 2000, 2000, 2000}));
    backoff.reset();
    EXPECT_EQ(backoff.next().count(), 200);
}

TEST(PlcClientTest, ABadAddressIsAConfigurationErrorNamingIt) {
    PlcClient::Settings settings;
    settings.address = "999.1.1.1";
    PlcClient client(settings);
    EXPECT_FALSE(client.connect());
    EXPECT_EQ(client.lastError().kind, PlcErrorKind::Configuration);
    EXPECT_NE(client.lastError().message.find("999.1.1.1"), std::string::npos);
}

TEST(PlcClientTest, AClosedPortIsALinkError) {
    int port = 0;
    {
        PlcEmulator plc;
        ASSERT_TRUE(plc.start());
        port = plc.port();
    }
    PlcClient client(settingsFor(port));
    EXPECT_FALSE(client.connect());
    EXPECT_EQ(client.lastError().kind, PlcErrorKind::Link);
    EXPECT_FALSE(client.connected());
}

TEST(PlcClientTest, DrivesThePlatformAndKeepsTheWatchdogFed) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start()) << plc.error();
    PlcClient client(settingsFor(plc.port()));
    ASSERT_TRUE(client.connect()) << client.lastError().message;
    ASSERT_TRUE(client.send(Command::Enable)) << client.lastError().message;
    ASSERT_TRUE(client.send(Command::Home)) << client.lastError().message;
    ASSERT_TRUE(pollUntil(client, [](const PlcStatus& s) { return s.readyForMotion() && s.has(kInPosition); }));

    EXPECT_FALSE(client.send(Command::MoveAbs, {400'000, 30'000, 90'000}));
    EXPECT_EQ(client.lastError().kind, PlcErrorKind::Rejected);
    EXPECT_NE(client.lastError().message.find("out of limits"), std::string::npos);

    ASSERT_TRUE(client.send(Command::MoveAbs, {40'000, 30'000, 90'000}));
    // The move takes longer than the 1 s watchdog: polling alone must keep the PLC satisfied.
    ASSERT_TRUE(pollUntil(client, [](const PlcStatus& s) { return s.has(kInPosition) && s.angleMdeg == 40'000; }));
    const auto status = client.poll();
    ASSERT_TRUE(status);
    EXPECT_FALSE(status->has(kPcCommLost));
}

// Assembling a large cloud, locating or saving takes the client's user away for seconds; the
// heartbeat is on the client's own timer, so the PLC's 1 s watchdog does not trip meanwhile.
TEST(PlcClientTest, TheHeartbeatGoesOnWhileTheUserIsBusyElsewhere) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start()) << plc.error();
    PlcClient client(settingsFor(plc.port()));
    ASSERT_TRUE(client.connect()) << client.lastError().message;
    ASSERT_TRUE(client.send(Command::Enable)) << client.lastError().message;
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // the work, 2.5 watchdog periods
    const auto status = client.poll();
    ASSERT_TRUE(status) << client.lastError().message;
    EXPECT_FALSE(status->has(kPcCommLost)) << "the PLC latched PC_COMM_LOST while the PC was busy";
}

// A user that hangs must not be covered for: past the hang limit the heartbeat stops and the
// PLC's watchdog does its job.
TEST(PlcClientTest, AUserSilentPastTheHangLimitLetsThePlcWatchdogTrip) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start()) << plc.error();
    PlcClient::Settings settings = settingsFor(plc.port());
    settings.hungAfter = std::chrono::milliseconds(300);
    PlcClient client(settings);
    ASSERT_TRUE(client.connect()) << client.lastError().message;
    ASSERT_TRUE(client.send(Command::Enable)) << client.lastError().message;
    std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // 0.3 s hang limit + 1 s watchdog, twice over
    const auto status = client.poll();
    ASSERT_TRUE(status) << client.lastError().message;
    EXPECT_TRUE(status->has(kPcCommLost)) << "a hung PC kept the PLC's watchdog fed";
}

TEST(PlcClientTest, AReconnectedClientContinuesTheSequence) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    std::uint16_t acknowledged = 0;
    {
        PlcClient first(settingsFor(plc.port()));
        ASSERT_TRUE(first.connect());
        ASSERT_TRUE(first.send(Command::Enable));
        ASSERT_TRUE(first.send(Command::Nop));
        acknowledged = first.lastSequence();
    }
    PlcClient second(settingsFor(plc.port()));
    ASSERT_TRUE(second.connect());
    EXPECT_EQ(second.lastSequence(), acknowledged);
    // Starting again at 1 would be ignored by the PLC; continuing from the ack is executed.
    ASSERT_TRUE(second.send(Command::Home)) << second.lastError().message;
    EXPECT_TRUE(pollUntil(second, [](const PlcStatus& s) { return s.has(kHomed); }));
}

TEST(PlcClientTest, ADroppedLinkIsReportedAndRecoverable) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    PlcClient client(settingsFor(plc.port()));
    ASSERT_TRUE(client.connect());
    ASSERT_TRUE(client.poll());
    plc.dropConnection();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_FALSE(client.poll());
    EXPECT_EQ(client.lastError().kind, PlcErrorKind::Link);
    EXPECT_FALSE(client.connected());
    ASSERT_TRUE(client.connect()) << client.lastError().message;
    EXPECT_TRUE(client.poll());
}

TEST(PlcClientTest, RepliesLaterThanTheResponseTimeoutAreALinkErrorAndDropped) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    PlcClient::Settings settings = settingsFor(plc.port());
    settings.responseTimeout = std::chrono::milliseconds(200);
    PlcClient client(settings);
    ASSERT_TRUE(client.connect());
    plc.setReplyDelay(std::chrono::milliseconds(500));
    EXPECT_FALSE(client.poll());
    EXPECT_EQ(client.lastError().kind, PlcErrorKind::Link);
    EXPECT_NE(client.lastError().message.find("timed out"), std::string::npos) << client.lastError().message;
    EXPECT_FALSE(client.connected()) << "closing drops the late reply, so it cannot be misread as the next one";
    plc.setReplyDelay(std::chrono::milliseconds(0));
    std::this_thread::sleep_for(std::chrono::milliseconds(600));  // the emulator finishes the late reply
    ASSERT_TRUE(client.connect()) << client.lastError().message;
    EXPECT_TRUE(client.poll());
}

TEST(PlcClientTest, AServerThatNeverAcknowledgesTimesOut) {
    // A plain Modbus register server takes the writes but runs no PLC program: nothing
    // acknowledges. (Our robot-side result server no longer takes writes at all.)
    RegisterServer server;
    ASSERT_TRUE(server.open("127.0.0.1", 0)) << server.error();
    server.start();
    PlcClient::Settings settings = settingsFor(server.port());
    settings.acknowledgeTimeout = std::chrono::milliseconds(200);
    PlcClient client(settings);
    ASSERT_TRUE(client.connect()) << client.lastError().message;
    EXPECT_FALSE(client.send(Command::Enable));
    EXPECT_EQ(client.lastError().kind, PlcErrorKind::AcknowledgeTimeout);
    EXPECT_FALSE(client.poll()) << "a server without PROTO_VER 0x0100 is not our PLC";
    EXPECT_EQ(client.lastError().kind, PlcErrorKind::Protocol);
}

}  // namespace
}  // namespace wltcl::hardware
