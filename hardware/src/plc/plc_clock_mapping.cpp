#include "wltcl/hardware/plc/plc_clock_mapping.h"

namespace wltcl::hardware {

PlcClockMapping::Reading PlcClockMapping::observe(std::uint32_t angleTimeMs, std::uint64_t receivedUs) {
    // The counter only rolls over after 49.7 days; any other step back is a restarted PLC, whose
    // clock has nothing to do with the one mapped so far.
    const bool rolledOver = angleTimeMs < last_ && last_ - angleTimeMs > 0x80000000u;
    if (started_ && angleTimeMs < last_ && !rolledOver) {
        reset();
        ++restarts_;
    }
    started_ = true;
    last_ = angleTimeMs;
    const std::uint64_t plcUs = unwrapper_.unwrap(angleTimeMs) * 1000;
    mapper_.observe(plcUs, receivedUs);
    return {plcUs, mapper_.toPc(plcUs)};
}

void PlcClockMapping::reset() {
    unwrapper_ = core::SensorClockUnwrapper();
    mapper_ = core::ClockMapper();
    started_ = false;
    last_ = 0;
}

}  // namespace wltcl::hardware
