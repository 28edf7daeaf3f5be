// The integrator's tools read what we publish: mbpoll and python3-pymodbus (Debian 12 packages,
// installed by scripts/install-dependencies.sh) decode the same corners from our Modbus servers.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "sample_result.h"
#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/publishing/result_server.h"

namespace wltcl::hardware {
namespace {

using testing::sampleResult;

std::vector<double> expectedCornersMm() {
    std::vector<double> values;
    for (const auto& point : sampleResult().keyPoints)
        for (int axis = 0; axis < 3; ++axis) values.push_back(static_cast<float>(point[axis] * 1000.0));
    return values;
}

std::string run(const std::string& command) {
    std::string output;
    if (FILE* pipe = popen((command + " 2>&1").c_str(), "r")) {
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
        pclose(pipe);
    }
    return output;
}

// mbpoll prints "[address]: \tvalue" per value.
std::vector<double> mbpollValues(const std::string& output) {
    std::vector<double> values;
    const std::regex line(R"(\[(\d+)\]:\s+(-?[0-9.eE+-]+))");
    for (std::sregex_iterator it(output.begin(), output.end(), line), end; it != end; ++it) values.push_back(std::stod((*it)[2]));
    return values;
}

TEST(ExternalClientsTest, MbpollReadsTheCornersWithTheDocumentedCommand) {
    if (!std::filesystem::exists("/usr/bin/mbpoll")) GTEST_SKIP() << "mbpoll is not installed (scripts/install-dependencies.sh installs it)";
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0)) << server.error();
    server.publish(sampleResult(), 9);
    const std::string output =
        run("/usr/bin/mbpoll -m tcp -p " + std::to_string(server.port()) + " -a 1 -0 -r 106 -c 24 -t 4:float -B -1 127.0.0.1");
    const std::vector<double> values = mbpollValues(output);
    ASSERT_EQ(values.size(), 24u) << output;
    const std::vector<double> expected = expectedCornersMm();
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(values[i], expected[i], 1e-3) << "value " << i;
}

TEST(ExternalClientsTest, MbpollReadsThePlcStatusBlock) {
    if (!std::filesystem::exists("/usr/bin/mbpoll")) GTEST_SKIP() << "mbpoll is not installed";
    PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    const std::string output = run("/usr/bin/mbpoll -m tcp -p " + std::to_string(plc.port()) + " -a 1 -0 -r 8 -c 1 -t 4:int -B -1 127.0.0.1");
    const std::vector<double> values = mbpollValues(output);
    ASSERT_EQ(values.size(), 1u) << output;
    EXPECT_EQ(values[0], 12'345) << "ACT_ANGLE_MDEG of the unhomed platform";
}

TEST(ExternalClientsTest, PymodbusDecodesTheCornersAndCannotOverwriteThem) {
    if (run("/usr/bin/python3 -c 'import pymodbus.client'").find("Error") != std::string::npos)
        GTEST_SKIP() << "python3-pymodbus (with python3-serial-asyncio) is not installed";
    ResultServer server;
    ASSERT_TRUE(server.start("127.0.0.1", 0)) << server.error();
    server.publish(sampleResult(), 9);
    const std::string script =
        "import struct\n"
        "from pymodbus.client import ModbusTcpClient\n"
        "c = ModbusTcpClient('127.0.0.1', port=" + std::to_string(server.port()) + ")\n"
        "assert c.connect()\n"
        "r = c.read_holding_registers(106, 48, slave=1).registers\n"
        "print(' '.join(repr(struct.unpack('>f', struct.pack('>HH', r[i], r[i+1]))[0]) for i in range(0, 48, 2)))\n"
        "print('write-refused' if c.write_registers(106, [0, 0], slave=1).isError() else 'write-accepted')\n";
    const std::string output = run("/usr/bin/python3 -c \"" + script + "\"");
    std::istringstream stream(output);
    std::vector<double> values(24);
    for (double& value : values) ASSERT_TRUE(static_cast<bool>(stream >> value)) << output;
    const std::vector<double> expected = expectedCornersMm();
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_NEAR(values[i], expected[i], 1e-3) << "value " << i;
    EXPECT_NE(output.find("write-refused"), std::string::npos) << output;
}

}  // namespace
}  // namespace wltcl::hardware
