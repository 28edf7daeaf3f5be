// The PC's view of the simulated S7-1200: a libmodbus client on loopback follows the sequence of
// hardware-interface.md 3.3-3.6 and sees what a real PLC program would do.
#include <gtest/gtest.h>

#include <modbus.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <functional>
#include <thread>

#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/publishing/register_codec.h"

namespace wltcl::hardware {
namespace {

using namespace plc;
using Status = std::array<std::uint16_t, kStatusRegisters>;

std::int32_t int32At(const Status& status, int address) {
    return unpackInt32({status[address], status[address + 1]}, WordOrder::HighWordFirst);
}

class PcSide {
public:
    explicit PcSide(int port) : context_(modbus_new_tcp("127.0.0.1", port)) {
        modbus_set_response_timeout(context_, 1, 0);
        connected_ = modbus_connect(context_) == 0;
    }
    ~PcSide() {
        modbus_close(context_);
        modbus_free(context_);
    }
    bool connected() const { return connected_; }

    bool readStatus(Status& status) {
        return modbus_read_registers(context_, kStatusAddress, kStatusRegisters, status.data()) == kStatusRegisters;
    }
    Status status() {
        Status status{};
        EXPECT_TRUE(readStatus(status));
        return status;
    }
    void heartbeat() { modbus_write_register(context_, kPcHeartbeat, ++heartbeat_); }

    // One FC16 of block C, as the PLC must see a command change atomically.
    CommandResult send(Command command, std::int32_t targetMdeg = 0, std::int32_t speedMdps = 0, std::int32_t startMdeg = 0,
                       std::int32_t endMdeg = 0, std::uint16_t watchdogMs = 0) {
        std::array<std::uint16_t, kCommandRegisters> block{};
        block[kCmdCode - kCommandAddress] = static_cast<std::uint16_t>(command);
        block[kCmdSeq - kCommandAddress] = ++sequence_;
        block[kPcHeartbeat - kCommandAddress] = ++heartbeat_;
        block[kWatchdogMs - kCommandAddress] = watchdogMs;
        put(block, kTarget, targetMdeg);
        put(block, kSpeed, speedMdps);
        put(block, kAccel, 180'000);
        put(block, kSweepStart, startMdeg);
        put(block, kSweepEnd, endMdeg);
        EXPECT_EQ(modbus_write_registers(context_, kCommandAddress, kCommandRegisters, block.data()), kCommandRegisters);
        EXPECT_TRUE(waitFor([&](const Status& s) { return s[kCmdAckSeq] == sequence_; })) << "no acknowledgement";
        return static_cast<CommandResult>(status()[kCmdResult]);
    }

    // Polls block S like the PC worker (every 20 ms here, with the heartbeat) until the condition holds.
    bool waitFor(const std::function<bool(const Status&)>& condition, std::chrono::seconds limit = std::chrono::seconds(10)) {
        const auto deadline = std::chrono::steady_clock::now() + limit;
        Status status{};
        while (std::chrono::steady_clock::now() < deadline) {
            if (readStatus(status) && condition(status)) return true;
            if (beating_) heartbeat();
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        return false;
    }
    void stopBeating() { beating_ = false; }
    std::uint16_t sequence() const { return sequence_; }
    modbus_t* context() { return context_; }

private:
    template <typename Block>
    static void put(Block& block, int address, std::int32_t value) {
        const RegisterPair pair = packInt32(value, WordOrder::HighWordFirst);
        block[static_cast<std::size_t>(address - kCommandAddress)] = pair.first;
        block[static_cast<std::size_t>(address - kCommandAddress + 1)] = pair.second;
    }

    modbus_t* context_;
    bool connected_ = false, beating_ = true;
    std::uint16_t sequence_ = 0, heartbeat_ = 0;
};

bool has(const Status& status, StatusBit bit) { return (status[kStatus] & bit) != 0; }

class PlcEmulatorTest : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(plc_.start()) << plc_.error(); }
    void enableAndHome(PcSide& pc) {
        ASSERT_EQ(pc.send(Command::Enable), CommandResult::Ok);
        ASSERT_EQ(pc.send(Command::Home), CommandResult::Ok);
        ASSERT_TRUE(pc.waitFor([](const Status& s) { return has(s, kHomed) && has(s, kInPosition); }));
    }
    PlcEmulator plc_;
};

TEST_F(PlcEmulatorTest, StartsReadyButDisabledAndUnhomed) {
    PcSide pc(plc_.port());
    ASSERT_TRUE(pc.connected());
    const Status status = pc.status();
    EXPECT_EQ(status[kProtoVer], kProtocolVersion);
    EXPECT_TRUE(has(status, kReady));
    EXPECT_TRUE(has(status, kRemoteEnabled));
    EXPECT_FALSE(has(status, kEnabled));
    EXPECT_FALSE(has(status, kHomed));
    EXPECT_EQ(int32At(status, kLimitMin), -5'000);
    EXPECT_EQ(int32At(status, kLimitMax), 365'000);
    EXPECT_TRUE(pc.waitFor([&](const Status& s) { return s[kPlcAlive] != status[kPlcAlive]; })) << "PLC_ALIVE must count";
}

TEST_F(PlcEmulatorTest, MotionIsRefusedUntilEnabledAndHomedAndOutsideTheLimits) {
    PcSide pc(plc_.port());
    EXPECT_EQ(pc.send(Command::Home), CommandResult::NotReady);
    ASSERT_EQ(pc.send(Command::Enable), CommandResult::Ok);
    EXPECT_EQ(pc.send(Command::MoveAbs, 10'000, 30'000), CommandResult::NotReady);  // not homed
    enableAndHome(pc);
    EXPECT_EQ(pc.send(Command::MoveAbs, 400'000, 30'000), CommandResult::OutOfLimits);
    EXPECT_EQ(pc.send(static_cast<Command>(42)), CommandResult::Unknown);
    EXPECT_NEAR(plc_.angleDegrees(), 0.0, 1e-3);
}

TEST_F(PlcEmulatorTest, AMoveArrivesAndAReplayedSequenceDoesNotMoveAgain) {
    PcSide pc(plc_.port());
    enableAndHome(pc);
    ASSERT_EQ(pc.send(Command::MoveAbs, 10'000, 90'000), CommandResult::Ok);
    ASSERT_TRUE(pc.waitFor([](const Status& s) { return has(s, kInPosition) && int32At(s, kActAngle) == 10'000; }));

    // The same CMD_SEQ again, now with another target: a reconnect replay must not re-trigger motion.
    std::array<std::uint16_t, 2> target{};
    const RegisterPair pair = packInt32(20'000, WordOrder::HighWordFirst);
    target = {pair.first, pair.second};
    ASSERT_EQ(modbus_write_registers(pc.context(), kTarget, 2, target.data()), 2);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    EXPECT_EQ(int32At(pc.status(), kActAngle), 10'000);
    EXPECT_EQ(pc.status()[kCmdAckSeq], pc.sequence());
}

TEST_F(PlcEmulatorTest, ASweepRunsAtTheProfileSpeedAndReportsDone) {
    PcSide pc(plc_.port());
    enableAndHome(pc);
    const std::uint32_t sweepBefore = static_cast<std::uint32_t>(int32At(pc.status(), kSweepId));
    EXPECT_EQ(pc.send(Command::StartSweep, 0, 60'000, 5'000, 40'000), CommandResult::NotReady) << "not at the start angle";
    ASSERT_EQ(pc.send(Command::MoveAbs, 5'000, 90'000), CommandResult::Ok);
    ASSERT_TRUE(pc.waitFor([](const Status& s) { return has(s, kInPosition) && int32At(s, kActAngle) == 5'000; }));
    ASSERT_EQ(pc.send(Command::StartSweep, 0, 60'000, 5'000, 40'000), CommandResult::Ok);
    EXPECT_EQ(static_cast<std::uint32_t>(int32At(pc.status(), kSweepId)), sweepBefore + 1);

    // Angle samples stamped with the PLC clock: monotonic, and at cruise the speed is the profile speed.
    std::int32_t lastAngle = -1, peakSpeed = 0;
    std::uint32_t lastTime = 0;
    bool monotonic = true;
    ASSERT_TRUE(pc.waitFor([&](const Status& s) {
        const std::int32_t angle = int32At(s, kActAngle);
        const auto time = static_cast<std::uint32_t>(int32At(s, kAngleTime));
        monotonic = monotonic && angle >= lastAngle && time >= lastTime;
        lastAngle = angle;
        lastTime = time;
        peakSpeed = std::max(peakSpeed, int32At(s, kActSpeed));
        return has(s, kSweepDone);
    }));
    EXPECT_TRUE(monotonic);
    EXPECT_EQ(peakSpeed, 60'000);
    const Status done = pc.status();
    EXPECT_EQ(int32At(done, kActAngle), 40'000);
    EXPECT_FALSE(has(done, kSweepActive));
}

TEST_F(PlcEmulatorTest, ALostHeartbeatStopsThePlatformUntilTheFaultIsReset) {
    PcSide pc(plc_.port());
    enableAndHome(pc);
    ASSERT_EQ(pc.send(Command::MoveAbs, 300'000, 30'000, 0, 0, 200), CommandResult::Ok);
    pc.stopBeating();
    ASSERT_TRUE(pc.waitFor([](const Status& s) { return has(s, kPcCommLost) && !has(s, kMoving); }));
    EXPECT_LT(plc_.angleDegrees(), 300.0) << "the controlled stop must end the move";
    EXPECT_EQ(pc.send(Command::MoveAbs, 0, 90'000), CommandResult::NotReady);
    EXPECT_EQ(pc.send(Command::ResetFault), CommandResult::Ok);
    EXPECT_FALSE(has(pc.status(), kPcCommLost));
}

TEST_F(PlcEmulatorTest, EmergencyStopHaltsAndLatchesAFault) {
    PcSide pc(plc_.port());
    enableAndHome(pc);
    ASSERT_EQ(pc.send(Command::MoveAbs, 300'000, 30'000), CommandResult::Ok);
    ASSERT_TRUE(pc.waitFor([](const Status& s) { return int32At(s, kActAngle) > 1'000; }));
    plc_.setEmergencyStop(true);
    ASSERT_TRUE(pc.waitFor([](const Status& s) { return has(s, kEstopActive) && has(s, kFault) && !has(s, kMoving); }));
    EXPECT_FALSE(has(pc.status(), kEnabled));
    EXPECT_EQ(pc.send(Command::Enable), CommandResult::NotReady);
    EXPECT_EQ(pc.send(Command::ResetFault), CommandResult::NotReady) << "cannot reset while the E-stop is pressed";
    plc_.setEmergencyStop(false);
    EXPECT_TRUE(has(pc.status(), kFault)) << "faults stay latched after release";
    EXPECT_EQ(pc.send(Command::ResetFault), CommandResult::Ok);
    EXPECT_EQ(pc.send(Command::Enable), CommandResult::Ok);
    EXPECT_TRUE(has(pc.status(), kReady));
}

TEST_F(PlcEmulatorTest, ADriveFaultIsReportedWithItsCode) {
    PcSide pc(plc_.port());
    enableAndHome(pc);
    plc_.setDriveFault(0x2310);
    ASSERT_TRUE(pc.waitFor([](const Status& s) { return has(s, kFault) && s[kFaultCode] == 0x2310; }));
    EXPECT_FALSE(has(pc.status(), kReady));
}

TEST_F(PlcEmulatorTest, ADroppedConnectionIsALinkErrorAndTheStateSurvivesAReconnect) {
    std::uint16_t acknowledged = 0;
    {
        PcSide pc(plc_.port());
        enableAndHome(pc);
        acknowledged = pc.sequence();
        plc_.dropConnection();
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        Status status{};
        EXPECT_FALSE(pc.readStatus(status));
        EXPECT_TRUE(errno == ECONNRESET || errno == EPIPE || errno == ETIMEDOUT || errno == EBADF) << modbus_strerror(errno);
    }
    PcSide again(plc_.port());
    ASSERT_TRUE(again.connected());
    const Status status = again.status();
    EXPECT_EQ(status[kCmdAckSeq], acknowledged) << "the PC continues from CMD_ACK_SEQ + 1";
    EXPECT_TRUE(has(status, kHomed));
}

}  // namespace
}  // namespace wltcl::hardware
