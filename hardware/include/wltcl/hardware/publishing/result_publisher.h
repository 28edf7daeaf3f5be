#pragma once

#include <cstdint>

#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/hardware/publishing/result_block.h"

namespace wltcl::hardware {

// Where located corners go: into the PLC's block R (PlcResultPublisher) or our own Modbus server
// for a robot that polls (ResultServer). Both replace the whole block in one step.
class ResultPublisher {
public:
    virtual ~ResultPublisher() = default;
    // false when the block could not be written (a lost link); the caller logs it.
    virtual bool publish(const core::LocatorResult& result, std::uint16_t scanId) = 0;
    virtual bool publishNoResult(ResultStatus status, std::uint16_t scanId) = 0;
};

}  // namespace wltcl::hardware
