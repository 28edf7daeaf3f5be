// The robot's view: a Modbus TCP client (libmodbus) reads block R from our server on loopback.
#include <gtest/gtest.h>

#include <limits>

#include <modbus.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "sample_result.h"
#include "wltcl/hardware/publishing/register_codec.h"
#include "wltcl/hardware/publishing/result_server.h"

namespace wltcl::hardware {
namespace {

using testing::sampleResult;

class Client {
public:
    explicit Client(int port) : context_(modbus_new_tcp("127.0.0.1", port)) {
        modbus_set_response_timeout(context_, 1, 0);
        connected_ = modbus_connect(context_) == 0;
    }
    ~Client() {
        modbus_close(context_);
        modbus_free(context_);
    }
    bool connected() const { return connected_; }
    bool read(int address, int count, std::uint16_t* out) { return modbus_read_registers(context_, address, count, out) == count; }
    int write(int address, std::uint16_t value) { return modbus_write_register(context_, address, value); }

private:
    modbus_t* context_;
    bool connected_ = false;
};

float floatAt(const std::uint16_t* block, int address) {
    const int i = address - kResultBlockAddress;
    return unpackFloat({block[i], block[i + 1]}, WordOrder::HighWordFirst);
}

TEST(ResultBlockTest, LayoutFollowsTheRegisterMap) {
    const ResultBlock block = encodeResultBlock(sampleResult(), 7, 1700000000u, 42);
    EXPECT_EQ(block[0], 7);
    EXPECT_EQ(block[1], 1);
    EXPECT_EQ(unpackUint32({block[2], block[3]}, WordOrder::HighWordFirst), 1700000000u);
    EXPECT_EQ(block[4], 1);
    EXPECT_EQ(block[5], 42);
    EXPECT_FLOAT_EQ(floatAt(block.data(), 106), 1000.0f);   // K1.x in mm
    EXPECT_FLOAT_EQ(floatAt(block.data(), 108), -2500.0f);  // K1.y
    EXPECT_FLOAT_EQ(floatAt(block.data(), 152), 2000.0f);   // K8.z = 2.0 m
    EXPECT_FLOAT_EQ(floatAt(block.data(), 160), 6000.0f);   // length
    EXPECT_FLOAT_EQ(floatAt(block.data(), 166), -12.5f);    // yaw in degrees
    const ResultBlock none = encodeNoResult(ResultStatus::NoVehicle, 8, 0, 43);
    EXPECT_EQ(none[1], 2);
    for (int i = 6; i < kResultBlockRegisters; ++i) EXPECT_EQ(none[static_cast<std::size_t>(i)], 0);
}

TEST(ResultBlockTest, AnUncertainResultReachesTheRobotAsStatusSixWithoutCorners) {
    core::LocatorResult uncertain = sampleResult();
    uncertain.status = core::LocateStatus::Uncertain;
    const ResultBlock block = encodeResultBlock(uncertain, 9, 1700000000u, 44);
    EXPECT_EQ(block[1], static_cast<std::uint16_t>(ResultStatus::Uncertain));
    EXPECT_EQ(block[1], 6);
    for (int i = 6; i < kResultBlockRegisters; ++i) EXPECT_EQ(block[static_cast<std::size_t>(i)], 0) << i;
}

// What a robot decodes is what was encoded: header and corners, high word first.
TEST(ResultBlockTest, DecodingGivesBackTheEncodedHeaderAndCorners) {
    const ResultBlockContents contents = decodeResultBlock(encodeResultBlock(sampleResult(), 7, 1700000000u, 42));
    EXPECT_EQ(contents.sequence, 7);
    EXPECT_EQ(contents.status, static_cast<std::uint16_t>(ResultStatus::Ok));
    EXPECT_EQ(contents.unixSeconds, 1700000000u);
    EXPECT_EQ(contents.scanId, 42);
    EXPECT_FLOAT_EQ(contents.cornersMm[0][0], 1000.0f);   // K1.x
    EXPECT_FLOAT_EQ(contents.cornersMm[0][1], -2500.0f);  // K1.y
    EXPECT_FLOAT_EQ(contents.cornersMm[7][2], 2000.0f);   // K8.z
}

// A NaN passes every < and > check; whatever let it through upstream, the robot never reads it
// under status Ok.
TEST(ResultBlockTest, ACornerThatIsNotAFiniteNumberIsNeverPublishedAsOk) {
    for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1.0e12}) {
        core::LocatorResult located = sampleResult();
        located.keyPoints[5].y() = bad;
        const ResultBlock block = encodeResultBlock(located, 10, 1700000000u, 45);
        EXPECT_EQ(block[1], static_cast<std::uint16_t>(ResultStatus::KeyPointsFailed)) << bad;
        for (int i = 6; i < kResultBlockRegisters; ++i) EXPECT_EQ(block[static_cast<std::size_t>(i)], 0) << i;
    }
    core::LocatorResult badRegion = sampleResult();
    badRegion.loadableRegion.yawDegrees = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(encodeResultBlock(badRegion, 11, 1700000000u, 46)[1], static_cast<std::uint16_t>(ResultStatus::KeyPointsFailed));
}

TEST(ResultServerTest, ARobotReadsTheLatestResultAndCannotWriteIt) {
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0)) << server.error();
    ASSERT_GT(server.port(), 0);
    Client robot(server.port());
    ASSERT_TRUE(robot.connected());

    std::uint16_t block[kResultBlockRegisters];
    ASSERT_TRUE(robot.read(kResultBlockAddress, kResultBlockRegisters, block));
    EXPECT_EQ(block[1], 0);  // no result before the first locate

    server.publish(sampleResult(), 5);
    ASSERT_TRUE(robot.read(kResultBlockAddress, kResultBlockRegisters, block));
    EXPECT_EQ(block[0], server.sequence());
    EXPECT_EQ(block[1], 1);
    EXPECT_EQ(block[5], 5);
    EXPECT_FLOAT_EQ(floatAt(block, 106), 1000.0f);

    server.publishNoResult(ResultStatus::None, 6);  // the next sweep starts
    ASSERT_TRUE(robot.read(kResultBlockAddress, kResultBlockRegisters, block));
    EXPECT_EQ(block[1], 0);
    EXPECT_FLOAT_EQ(floatAt(block, 106), 0.0f);

    EXPECT_EQ(robot.write(101, 1), -1);
    EXPECT_EQ(errno, EMBXILFUN);
    EXPECT_EQ(robot.write(10, 1234), -1);  // outside block R too: robots only read
}

// Every function code but the two reads is answered with ILLEGAL FUNCTION, and none of them
// changes a register: a mask write (FC22) or a read/write (FC23) once forged STATUS = 1.
TEST(ResultServerTest, NoFunctionCodeButTheReadsIsServed) {
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0)) << server.error();
    server.publishNoResult(ResultStatus::KeyPointsFailed, 3);
    std::uint16_t before[kResultBlockRegisters];
    {
        Client robot(server.port());
        ASSERT_TRUE(robot.read(kResultBlockAddress, kResultBlockRegisters, before));
    }
    for (int function = 1; function <= 127; ++function) {
        if (function == MODBUS_FC_READ_HOLDING_REGISTERS || function == MODBUS_FC_READ_INPUT_REGISTERS) continue;
        // A connection of its own per code: the server sizes a request by its function code, so
        // one payload cannot suit every code on one connection.
        modbus_t* attacker = modbus_new_tcp("127.0.0.1", server.port());
        ASSERT_EQ(modbus_connect(attacker), 0) << function;
        modbus_set_response_timeout(attacker, 1, 0);
        // Unit id, function, then a payload that would write STATUS = 1 for the write codes.
        std::uint8_t request[] = {1, static_cast<std::uint8_t>(function), 0, 101, 0, 1, 2, 0, 1, 0, 1, 2, 0, 1};
        ASSERT_GT(modbus_send_raw_request(attacker, request, sizeof request), 0) << function;
        std::uint8_t reply[MODBUS_TCP_MAX_ADU_LENGTH];
        const int size = modbus_receive_confirmation(attacker, reply);
        ASSERT_GT(size, 8) << "no reply to function " << function;
        EXPECT_EQ(reply[7], function | 0x80) << function;
        EXPECT_EQ(reply[8], MODBUS_EXCEPTION_ILLEGAL_FUNCTION) << function;
        modbus_close(attacker);
        modbus_free(attacker);
    }
    std::uint16_t after[kResultBlockRegisters];
    Client robot(server.port());
    ASSERT_TRUE(robot.read(kResultBlockAddress, kResultBlockRegisters, after));
    for (int i = 0; i < kResultBlockRegisters; ++i) EXPECT_EQ(after[i], before[i]) << "register " << 100 + i;
}

// A robot that rebooted leaves its old connection open and silent: the new one must be
// served at once, and the silent one closed after the idle timeout.
TEST(ResultServerTest, ASilentClientLocksNobodyOutAndIsClosedWhenIdle) {
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0, 300)) << server.error();
    server.publish(sampleResult(), 5);
    Client silent(server.port());
    ASSERT_TRUE(silent.connected());
    std::uint16_t block[kResultBlockRegisters];
    {
        Client robot(server.port());
        ASSERT_TRUE(robot.connected());
        ASSERT_TRUE(robot.read(kResultBlockAddress, kResultBlockRegisters, block)) << modbus_strerror(errno);
        EXPECT_EQ(block[1], 1);
    }
    // Several robots (and a PLC) at once, with the silent one still connected.
    std::vector<std::unique_ptr<Client>> robots;
    for (int i = 0; i < 4; ++i) robots.push_back(std::make_unique<Client>(server.port()));
    for (auto& robot : robots) EXPECT_TRUE(robot->read(kResultBlockAddress, kResultBlockRegisters, block));

    // Well past the idle timeout the silent connection has been closed by the server.
    std::this_thread::sleep_for(std::chrono::milliseconds(2000));
    EXPECT_FALSE(silent.read(kResultBlockAddress, kResultBlockRegisters, block));
}

// More connections than places: the newest is served, the one idle longest gives way.
TEST(ResultServerTest, ANewConnectionTakesThePlaceOfTheOneIdleLongest) {
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0)) << server.error();
    std::vector<std::unique_ptr<Client>> stale;
    for (int i = 0; i < RegisterServer::kMaximumClients; ++i) {
        stale.push_back(std::make_unique<Client>(server.port()));
        ASSERT_TRUE(stale.back()->connected());
    }
    std::uint16_t block[kResultBlockRegisters];
    for (int i = 1; i < RegisterServer::kMaximumClients; ++i)  // all but the first speak
        ASSERT_TRUE(stale[i]->read(kResultBlockAddress, 1, block));
    Client robot(server.port());
    ASSERT_TRUE(robot.connected());
    EXPECT_TRUE(robot.read(kResultBlockAddress, kResultBlockRegisters, block)) << modbus_strerror(errno);
    EXPECT_FALSE(stale[0]->read(kResultBlockAddress, 1, block)) << "the longest idle connection gave way";
    EXPECT_TRUE(stale[1]->read(kResultBlockAddress, 1, block));
}

TEST(ResultServerTest, ABusyPortIsReported) {
    ResultServer first;
    ASSERT_TRUE(first.start("127.0.0.1", 0));
    ResultServer second;
    EXPECT_FALSE(second.start("127.0.0.1", first.port()));
    EXPECT_NE(second.error().find("cannot listen"), std::string::npos);
}

}  // namespace
}  // namespace wltcl::hardware
