#pragma once

// The integrator's tools, driven from tests: mbpoll and python3-pymodbus (Debian 12 packages,
// installed by scripts/install-dependencies.sh).
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace wltcl::hardware::testing {

inline std::string runCommand(const std::string& command) {
    std::string output;
    if (FILE* pipe = popen((command + " 2>&1").c_str(), "r")) {
        char buffer[512];
        while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
        pclose(pipe);
    }
    return output;
}

inline bool haveMbpoll() { return std::filesystem::exists("/usr/bin/mbpoll"); }

inline bool havePymodbus() {
    return runCommand("/usr/bin/python3 -c 'import pymodbus.client'").find("Error") == std::string::npos;
}

// The documented integrator command: the 8 corners as 24 float32, high word first.
inline std::string mbpollCornersCommand(int port) {
    return "/usr/bin/mbpoll -m tcp -p " + std::to_string(port) + " -a 1 -0 -r 106 -c 24 -t 4:float -B -1 127.0.0.1";
}

// mbpoll prints "[address]: \tvalue" per value.
inline std::vector<double> mbpollValues(const std::string& output) {
    std::vector<double> values;
    const std::regex line(R"(\[(\d+)\]:\s+(-?[0-9.eE+-]+))");
    for (std::sregex_iterator it(output.begin(), output.end(), line), end; it != end; ++it) values.push_back(std::stod((*it)[2]));
    return values;
}

// A pymodbus client that prints the 24 corner values; `extra` runs after, with `c` connected.
inline std::string pymodbusCorners(int port, const std::string& extra = {}) {
    const std::string script =
        "import struct\n"
        "from pymodbus.client import ModbusTcpClient\n"
        "c = ModbusTcpClient('127.0.0.1', port=" + std::to_string(port) + ")\n"
        "assert c.connect()\n"
        "r = c.read_holding_registers(106, 48, slave=1).registers\n"
        "print(' '.join(repr(struct.unpack('>f', struct.pack('>HH', r[i], r[i+1]))[0]) for i in range(0, 48, 2)))\n" + extra;
    return runCommand("/usr/bin/python3 -c \"" + script + "\"");
}

inline std::vector<double> parseValues(const std::string& output, std::size_t count) {
    std::istringstream stream(output);
    std::vector<double> values;
    double value = 0;
    while (values.size() < count && stream >> value) values.push_back(value);
    return values;
}

}  // namespace wltcl::hardware::testing
