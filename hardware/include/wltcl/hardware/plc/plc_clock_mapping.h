#pragma once

#include <cstdint>

#include "wltcl/core/measurement/clock_mapper.h"
#include "wltcl/core/measurement/raw_sweep.h"

namespace wltcl::hardware {

// The PLC's ANGLE_TIME_MS clock on the PC clock, learned from every status read the client makes
// and kept from one sweep to the next. A mapping that started afresh with each sweep had only the
// sweep's own first reads to learn the link's delay from; when the PC was starved at that moment
// every angle of the sweep took a time tens of milliseconds late (issue 12's soak). The PLC clock
// stepping back means the PLC restarted: the mapping starts again from that read.
class PlcClockMapping {
public:
    struct Reading {
        std::uint64_t plcUs = 0;  // ANGLE_TIME on the PLC's clock, unwrapped, microseconds
        std::uint64_t pcUs = 0;   // the same instant on the PC clock
    };

    // A status whose angle was latched at `angleTimeMs` (PLC clock) arrived at `receivedUs`.
    Reading observe(std::uint32_t angleTimeMs, std::uint64_t receivedUs);
    // A new connection may be to a PLC that restarted while we were away.
    void reset();
    std::uint64_t restarts() const { return restarts_; }

private:
    core::SensorClockUnwrapper unwrapper_;
    core::ClockMapper mapper_;
    bool started_ = false;
    std::uint32_t last_ = 0;
    std::uint64_t restarts_ = 0;
};

}  // namespace wltcl::hardware
