// libFuzzer target for the robot's result server's request path: whatever bytes a client sends
// to the Modbus TCP port, the server must stay up, answer only reads, and never change a
// register (an FC22 mask write and an FC23 read/write once forged a result). Each input is sent
// on a fresh loopback connection to one server set up as the result server is (read-only); the
// registers hold a known pattern, checked after every input. libmodbus is not instrumented, so
// coverage cannot lead the fuzzer to a valid frame: most inputs are wrapped in a correct MBAP
// header (transaction, protocol 0, length, unit), the rest go out raw.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "wltcl/hardware/modbus/register_server.h"

namespace {

using wltcl::hardware::RegisterServer;

std::uint16_t pattern(int address) { return static_cast<std::uint16_t>(address * 7 + 1); }

RegisterServer& server() {
    static const std::unique_ptr<RegisterServer> instance = [] {
        auto s = std::make_unique<RegisterServer>();
        if (!s->open("127.0.0.1", 0)) __builtin_trap();
        {
            const auto lock = s->lock();
            for (int i = 0; i < RegisterServer::kRegisterCount; ++i) s->registers()[i] = pattern(i);
        }
        RegisterServer::Hooks hooks;
        hooks.readOnly = true;
        s->start(hooks);
        return s;
    }();
    return *instance;
}

int connectToServer() {
    const int socket = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(server().port()));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(socket, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) __builtin_trap();
    return socket;
}

// Reads what the server answers until it closes the connection or stays silent for 50 ms.
void drain(int socket) {
    char buffer[512];
    pollfd readable{socket, POLLIN, 0};
    while (::poll(&readable, 1, 50) > 0 && ::recv(socket, buffer, sizeof buffer, 0) > 0) {
    }
}

// Selector byte even: [unit][PDU...] framed with a correct MBAP header; odd: the bytes as they are.
std::vector<std::uint8_t> requestFrom(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || (data[0] & 1) != 0) return {data, data + size};
    const std::size_t pdu = size - 1;  // the unit byte and the PDU
    const std::vector<std::uint8_t> header = {0x00, 0x01, 0x00, 0x00, static_cast<std::uint8_t>(pdu >> 8),
                                              static_cast<std::uint8_t>(pdu & 0xFF)};
    std::vector<std::uint8_t> frame(header);
    frame.insert(frame.end(), data + 1, data + size);
    return frame;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const int socket = connectToServer();  // traps when the server no longer accepts
    const std::vector<std::uint8_t> request = requestFrom(data, size);
    ::send(socket, request.data(), request.size(), MSG_NOSIGNAL);
    ::shutdown(socket, SHUT_WR);  // the request ends here: a partial frame is not waited for
    drain(socket);
    ::close(socket);
    const auto lock = server().lock();
    for (int i = 0; i < RegisterServer::kRegisterCount; ++i)
        if (server().registers()[i] != pattern(i)) __builtin_trap();  // a request wrote a register
    return 0;
}
