#include "wltcl/hardware/modbus/register_server.h"

#include <modbus.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>

namespace wltcl::hardware {
namespace {

// Both select() and modbus_receive() wake this often, so close() never waits longer.
constexpr int kPollMicroseconds = 100'000;
// Keepalive probes after 2 s of silence, every second, 3 of them: a dead peer is found in
// about 5 s even where the idle timeout was set longer.
constexpr int kKeepaliveIdleSeconds = 2, kKeepaliveIntervalSeconds = 1, kKeepaliveProbes = 3;

using Clock = std::chrono::steady_clock;

void keepAlive(int socket) {
    const int on = 1;
    setsockopt(socket, SOL_SOCKET, SO_KEEPALIVE, &on, sizeof on);
    setsockopt(socket, IPPROTO_TCP, TCP_KEEPIDLE, &kKeepaliveIdleSeconds, sizeof kKeepaliveIdleSeconds);
    setsockopt(socket, IPPROTO_TCP, TCP_KEEPINTVL, &kKeepaliveIntervalSeconds, sizeof kKeepaliveIntervalSeconds);
    setsockopt(socket, IPPROTO_TCP, TCP_KEEPCNT, &kKeepaliveProbes, sizeof kKeepaliveProbes);
}

}  // namespace

struct RegisterServer::Client {
    int socket = -1;
    Clock::time_point lastHeard;
};

RegisterServer::RegisterServer() = default;

RegisterServer::~RegisterServer() { close(); }

bool RegisterServer::open(const std::string& address, int port) {
    close();
    context_ = modbus_new_tcp(address.c_str(), port);
    mapping_ = modbus_mapping_new_start_address(0, 0, 0, 0, 0, kRegisterCount, 0, 0);
    if (!context_ || !mapping_) {
        error_ = "cannot create the Modbus server";
        close();
        return false;
    }
    listenSocket_ = modbus_tcp_listen(context_, kMaximumClients);
    if (listenSocket_ < 0) {
        error_ = "cannot listen on " + address + ":" + std::to_string(port) + ": " + modbus_strerror(errno);
        close();
        return false;
    }
    sockaddr_in bound{};
    socklen_t length = sizeof bound;
    getsockname(listenSocket_, reinterpret_cast<sockaddr*>(&bound), &length);
    port_ = ntohs(bound.sin_port);
    return true;
}

void RegisterServer::start(Hooks hooks) {
    hooks_ = std::move(hooks);
    running_ = true;
    thread_ = std::thread([this] { serve(); });
}

void RegisterServer::close() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
    if (listenSocket_ >= 0) ::close(listenSocket_);
    listenSocket_ = -1;
    if (mapping_) modbus_mapping_free(mapping_);
    mapping_ = nullptr;
    if (context_) modbus_free(context_);
    context_ = nullptr;
}

std::uint16_t* RegisterServer::registers() const { return mapping_ ? mapping_->tab_registers : nullptr; }

void RegisterServer::serve() {
    std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
    std::vector<Client> clients;
    auto closeClient = [](Client& client) {
        ::close(client.socket);
        client.socket = -1;
    };
    auto forgetClosed = [&] {
        clients.erase(std::remove_if(clients.begin(), clients.end(), [](const Client& c) { return c.socket < 0; }),
                      clients.end());
    };
    modbus_set_indication_timeout(context_, 0, kPollMicroseconds);
    while (running_) {
        if (hooks_.dropConnection && hooks_.dropConnection()) {
            for (auto& client : clients) closeClient(client);
            forgetClosed();
        }
        fd_set readable;
        FD_ZERO(&readable);
        FD_SET(listenSocket_, &readable);
        int highest = listenSocket_;
        for (const auto& client : clients) {
            FD_SET(client.socket, &readable);
            highest = std::max(highest, client.socket);
        }
        timeval wait{0, kPollMicroseconds};
        const int ready = select(highest + 1, &readable, nullptr, nullptr, &wait);
        if (ready > 0) {
            for (auto& client : clients)
                if (FD_ISSET(client.socket, &readable) && !serveRequest(client, query)) closeClient(client);
            if (FD_ISSET(listenSocket_, &readable)) acceptClient(clients);
        }
        const auto idleLimit = std::chrono::milliseconds(hooks_.idleTimeoutMs);
        const auto now = Clock::now();
        for (auto& client : clients)
            if (client.socket >= 0 && now - client.lastHeard > idleLimit) closeClient(client);
        forgetClosed();
    }
    for (auto& client : clients) closeClient(client);
    modbus_set_socket(context_, -1);
}

void RegisterServer::acceptClient(std::vector<Client>& clients) {
    const int socket = modbus_tcp_accept(context_, &listenSocket_);
    if (socket < 0) return;
    keepAlive(socket);
    if (static_cast<int>(clients.size()) >= kMaximumClients) {
        // All places taken: the connection idle longest is most likely a dead peer.
        auto oldest = std::min_element(clients.begin(), clients.end(), [](const Client& a, const Client& b) {
            return a.lastHeard < b.lastHeard;
        });
        ::close(oldest->socket);
        clients.erase(oldest);
    }
    clients.push_back({socket, Clock::now()});
}

bool RegisterServer::serveRequest(Client& client, std::uint8_t* query) {
    modbus_set_socket(context_, client.socket);
    const int size = modbus_receive(context_, query);
    if (size < 0) return errno == ETIMEDOUT;  // else the client went away or sent garbage
    client.lastHeard = Clock::now();
    if (size == 0) return true;  // a request for another unit
    const int function = query[modbus_get_header_length(context_)];
    if (hooks_.readOnly && function != MODBUS_FC_READ_HOLDING_REGISTERS &&
        function != MODBUS_FC_READ_INPUT_REGISTERS) {
        modbus_reply_exception(context_, query, MODBUS_EXCEPTION_ILLEGAL_FUNCTION);
        return true;
    }
    if (refused(query)) {
        modbus_reply_exception(context_, query, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
        return true;
    }
    if (hooks_.beforeReply) hooks_.beforeReply();
    std::lock_guard<std::mutex> lock(mutex_);
    return modbus_reply(context_, query, size, mapping_) >= 0;
}

bool RegisterServer::refused(const std::uint8_t* query) const {
    if (!hooks_.refuseWrite) return false;
    const int offset = modbus_get_header_length(context_);
    const int function = query[offset];
    const int address = (query[offset + 1] << 8) | query[offset + 2];
    int count = 0;
    int target = address;
    if (function == MODBUS_FC_WRITE_SINGLE_REGISTER || function == MODBUS_FC_MASK_WRITE_REGISTER) count = 1;
    if (function == MODBUS_FC_WRITE_MULTIPLE_REGISTERS) count = (query[offset + 3] << 8) | query[offset + 4];
    if (function == MODBUS_FC_WRITE_AND_READ_REGISTERS) {  // its write part follows the read part
        target = (query[offset + 5] << 8) | query[offset + 6];
        count = (query[offset + 7] << 8) | query[offset + 8];
    }
    return count > 0 && hooks_.refuseWrite(target, count);
}

}  // namespace wltcl::hardware
