#include "wltcl/hardware/publishing/result_server.h"

#include <cstring>

namespace wltcl::hardware {
namespace {

bool touchesResultBlock(int address, int count) {
    return address < kResultBlockAddress + kResultBlockRegisters && address + count > kResultBlockAddress;
}

}  // namespace

ResultServer::ResultServer() = default;

ResultServer::~ResultServer() { stop(); }

bool ResultServer::start(const std::string& address, int port, int idleTimeoutMs) {
    stop();
    if (!server_.open(address, port)) return false;
    publishNoResult(ResultStatus::None, 0);  // never a stale result at start-up
    RegisterServer::Hooks hooks;
    hooks.refuseWrite = touchesResultBlock;  // only the locator may change the result
    hooks.readOnly = true;                   // robots read; nothing else reaches a register
    hooks.idleTimeoutMs = idleTimeoutMs;
    server_.start(std::move(hooks));
    return true;
}

void ResultServer::stop() { server_.close(); }

std::uint16_t ResultServer::nextSequence() {
    sequence_ = nextResultSequence(sequence_);
    return sequence_;
}

void ResultServer::write(const ResultBlock& block) {
    const auto lock = server_.lock();
    std::memcpy(server_.registers() + kResultBlockAddress, block.data(), sizeof(std::uint16_t) * block.size());
}

bool ResultServer::publish(const core::LocatorResult& result, std::uint16_t scanId) {
    write(encodeResultBlock(result, nextSequence(), resultTimeNow(), scanId));
    return true;
}

bool ResultServer::publishNoResult(ResultStatus status, std::uint16_t scanId) {
    write(encodeNoResult(status, nextSequence(), resultTimeNow(), scanId));
    return true;
}

}  // namespace wltcl::hardware
