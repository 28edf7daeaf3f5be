#pragma once

#include <cstdint>

#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/hardware/plc/plc_client.h"
#include "wltcl/hardware/publishing/result_block.h"
#include "wltcl/hardware/publishing/result_publisher.h"

namespace wltcl::hardware {

// Writes block R into the PLC (hardware-interface.md 3.4): begin() after every connect
// continues RESULT_SEQ from the PLC's value and invalidates the block, so a robot never takes
// corners of an earlier sweep for new ones. Runs on the thread that owns the client.
class PlcResultPublisher final : public ResultPublisher {
public:
    explicit PlcResultPublisher(PlcClient& client) : client_(client) {}

    bool begin();
    bool publish(const core::LocatorResult& result, std::uint16_t scanId) override;
    bool publishNoResult(ResultStatus status, std::uint16_t scanId) override;
    std::uint16_t sequence() const { return sequence_; }

private:
    PlcClient& client_;
    std::uint16_t sequence_ = 0;
};

}  // namespace wltcl::hardware
