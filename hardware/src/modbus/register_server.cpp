#include "wltcl/hardware/modbus/register_server.h"

#include <modbus.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>

namespace wltcl::hardware {
namespace {

// Both select() and modbus_receive() wake this often, so close() never waits longer.
constexpr int kPollMicroseconds = 100'000;

}  // namespace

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
    listenSocket_ = modbus_tcp_listen(context_, 1);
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
    while (running_) {
        fd_set readable;
        FD_ZERO(&readable);
        FD_SET(listenSocket_, &readable);
        timeval wait{0, kPollMicroseconds};
        if (select(listenSocket_ + 1, &readable, nullptr, nullptr, &wait) <= 0) continue;
        if (modbus_tcp_accept(context_, &listenSocket_) < 0) continue;
        modbus_set_indication_timeout(context_, 0, kPollMicroseconds);
        serveClient(query);
        ::close(modbus_get_socket(context_));
        modbus_set_socket(context_, -1);
    }
}

void RegisterServer::serveClient(std::uint8_t* query) {
    const auto dropRequested = [this] { return hooks_.dropConnection && hooks_.dropConnection(); };
    while (running_ && !dropRequested()) {
        const int size = modbus_receive(context_, query);
        if (size < 0) {
            if (errno == ETIMEDOUT) continue;
            return;  // the client went away
        }
        if (size == 0 || dropRequested()) continue;
        const int function = query[modbus_get_header_length(context_)];
        if (hooks_.readOnly && function != MODBUS_FC_READ_HOLDING_REGISTERS &&
            function != MODBUS_FC_READ_INPUT_REGISTERS) {
            modbus_reply_exception(context_, query, MODBUS_EXCEPTION_ILLEGAL_FUNCTION);
            continue;
        }
        if (refused(query)) {
            modbus_reply_exception(context_, query, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
            continue;
        }
        if (hooks_.beforeReply) hooks_.beforeReply();
        std::lock_guard<std::mutex> lock(mutex_);
        modbus_reply(context_, query, size, mapping_);
    }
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
