// The integrator's tools read what we publish: mbpoll and python3-pymodbus (Debian 12 packages,
// installed by scripts/install-dependencies.sh) decode the same corners from our Modbus servers.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sample_result.h"
#include "../support/external_clients.h"
#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/publishing/result_server.h"

namespace wltcl::hardware {
namespace {

using testing::sampleResult;
using namespace testing;

std::vector<double> expectedCornersMm() {
    std::vector<double> values;
    for (const auto& point : sampleResult().keyPoints)
        for (int axis = 0; axis < 3; ++axis) values.push_back(static_cast<float>(point[axis] * 1000.0));
    return values;
}

TEST(ExternalClientsTest, MbpollReadsTheCornersWithTheDocumentedCommand) {
    if (!haveMbpoll()) GTEST_SKIP() << "mbpoll is not installed (scripts/install-dependencies.sh installs it)";
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0)) << server.error();
    server.publish(sampleResult(), 9);
    const std::string output = runCommand(mbpollCornersCommand(server.port()));
    const std::vector<double> values = mbpollValues(output);
    ASSERT_EQ(values.size(), 24u) << output;
    const std::vector<double> expected = expectedCornersMm();
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(values[i], expected[i], 1e-3) << "value " << i;
}

TEST(ExternalClientsTest, MbpollReadsThePlcStatusBlock) {
    if (!haveMbpoll()) GTEST_SKIP() << "mbpoll is not installed";
    PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    const std::string output = runCommand("/usr/bin/mbpoll -m tcp -p " + std::to_string(plc.port()) + " -a 1 -0 -r 8 -c 1 -t 4:int -B -1 127.0.0.1");
    const std::vector<double> values = mbpollValues(output);
    ASSERT_EQ(values.size(), 1u) << output;
    EXPECT_EQ(values[0], 12'345) << "ACT_ANGLE_MDEG of the unhomed platform";
}

TEST(ExternalClientsTest, PymodbusDecodesTheCornersAndCannotOverwriteThem) {
    if (!havePymodbus()) GTEST_SKIP() << "python3-pymodbus (with python3-serial-asyncio) is not installed";
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0)) << server.error();
    server.publish(sampleResult(), 9);
    const std::string output =
        pymodbusCorners(server.port(), "print('write-refused' if c.write_registers(106, [0, 0], slave=1).isError() else 'write-accepted')\n");
    const std::vector<double> values = parseValues(output, 24);
    ASSERT_EQ(values.size(), 24u) << output;
    const std::vector<double> expected = expectedCornersMm();
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(values[i], expected[i], 1e-3) << "value " << i;
    EXPECT_NE(output.find("write-refused"), std::string::npos) << output;
}

}  // namespace
}  // namespace wltcl::hardware
