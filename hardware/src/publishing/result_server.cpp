#include "wltcl/hardware/publishing/result_server.h"

#include <modbus.h>
#include <netinet/in.h>
#include <sys/select.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace wltcl::hardware {
namespace {

constexpr int kRegisters = 200;
constexpr int kPollMicroseconds = 200'000;

bool touchesResultBlock(int address, int count) {
    return address < kResultBlockAddress + kResultBlockRegisters && address + count > kResultBlockAddress;
}

}  // namespace

ResultServer::ResultServer() = default;

ResultServer::~ResultServer() { stop(); }

bool ResultServer::start(const std::string& address, int port) {
    stop();
    context_ = modbus_new_tcp(address.c_str(), port);
    mapping_ = modbus_mapping_new_start_address(0, 0, 0, 0, 0, kRegisters, 0, 0);
    if (!context_ || !mapping_) {
        error_ = "cannot create the Modbus server";
        stop();
        return false;
    }
    listenSocket_ = modbus_tcp_listen(context_, 1);
    if (listenSocket_ < 0) {
        error_ = "cannot listen on " + address + ":" + std::to_string(port) + ": " + modbus_strerror(errno);
        stop();
        return false;
    }
    sockaddr_in bound{};
    socklen_t length = sizeof bound;
    getsockname(listenSocket_, reinterpret_cast<sockaddr*>(&bound), &length);
    port_ = ntohs(bound.sin_port);
    publishNoResult(ResultStatus::None, 0);  // never a stale result at start-up
    running_ = true;
    thread_ = std::thread([this] { serve(); });
    return true;
}

void ResultServer::stop() {
    running_ = false;
    if (thread_.joinable()) thread_.join();
    if (listenSocket_ >= 0) ::close(listenSocket_);
    listenSocket_ = -1;
    if (mapping_) modbus_mapping_free(mapping_);
    mapping_ = nullptr;
    if (context_) modbus_free(context_);
    context_ = nullptr;
}

void ResultServer::serve() {
    std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
    while (running_) {
        fd_set readable;
        FD_ZERO(&readable);
        FD_SET(listenSocket_, &readable);
        timeval wait{0, kPollMicroseconds};
        if (select(listenSocket_ + 1, &readable, nullptr, nullptr, &wait) <= 0) continue;
        if (modbus_tcp_accept(context_, &listenSocket_) < 0) continue;
        modbus_set_indication_timeout(context_, 0, kPollMicroseconds);
        while (running_) {
            const int size = modbus_receive(context_, query);
            if (size < 0) {
                if (errno == ETIMEDOUT) continue;
                break;  // the client went away
            }
            if (size == 0) continue;
            const int offset = modbus_get_header_length(context_);
            const int function = query[offset];
            const int address = (query[offset + 1] << 8) | query[offset + 2];
            int count = 0;
            if (function == MODBUS_FC_WRITE_SINGLE_REGISTER) count = 1;
            if (function == MODBUS_FC_WRITE_MULTIPLE_REGISTERS) count = (query[offset + 3] << 8) | query[offset + 4];
            if (count > 0 && touchesResultBlock(address, count)) {
                modbus_reply_exception(context_, query, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
                continue;
            }
            std::lock_guard<std::mutex> lock(mutex_);
            modbus_reply(context_, query, size, mapping_);
        }
        ::close(modbus_get_socket(context_));
        modbus_set_socket(context_, -1);
    }
}

std::uint16_t ResultServer::nextSequence() {
    sequence_ = nextResultSequence(sequence_);
    return sequence_;
}

void ResultServer::write(const ResultBlock& block) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::memcpy(mapping_->tab_registers + kResultBlockAddress, block.data(), sizeof(std::uint16_t) * block.size());
}

void ResultServer::publish(const core::LocatorResult& result, std::uint16_t scanId) {
    write(encodeResultBlock(result, nextSequence(), resultTimeNow(), scanId));
}

void ResultServer::publishNoResult(ResultStatus status, std::uint16_t scanId) {
    write(encodeNoResult(status, nextSequence(), resultTimeNow(), scanId));
}

}  // namespace wltcl::hardware
