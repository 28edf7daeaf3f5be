#pragma once

#include <cstdint>
#include <string>

#include "wltcl/hardware/modbus/register_server.h"
#include "wltcl/hardware/publishing/result_block.h"
#include "wltcl/hardware/publishing/result_publisher.h"

namespace wltcl::hardware {

// The project's own Modbus TCP server for a robot or PLC that polls the result (hardware-
// interface.md 1): 200 holding registers from address 0 with block R at 100-167. Clients may
// read anything; a write into block R is refused with an illegal-address exception, because
// only the locator may change the result. Bound to 127.0.0.1 unless configured; port 0 picks a
// free port. Serves several robots at once on its own thread (RegisterServer).
class ResultServer final : public ResultPublisher {
public:
    ResultServer();
    ~ResultServer();
    ResultServer(const ResultServer&) = delete;
    ResultServer& operator=(const ResultServer&) = delete;

    // Starts listening; false with the reason in error() when the address cannot be bound.
    // A robot connection silent for idleTimeoutMs is closed, so that a rebooted robot's dead
    // connection never holds a place (up to RegisterServer::kMaximumClients at once).
    bool start(const std::string& address = "127.0.0.1", int port = 502,
               int idleTimeoutMs = RegisterServer::kDefaultIdleTimeoutMs);
    void stop();
    int port() const { return server_.port(); }
    const std::string& error() const { return server_.error(); }

    // Replaces block R in one step (under the mapping's lock) with a new sequence number.
    bool publish(const core::LocatorResult& result, std::uint16_t scanId) override;
    bool publishNoResult(ResultStatus status, std::uint16_t scanId) override;
    std::uint16_t sequence() const { return sequence_; }

private:
    void write(const ResultBlock& block);
    std::uint16_t nextSequence();

    RegisterServer server_;
    std::uint16_t sequence_ = 0;
};

}  // namespace wltcl::hardware
