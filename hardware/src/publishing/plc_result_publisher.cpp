#include "wltcl/hardware/publishing/plc_result_publisher.h"

namespace wltcl::hardware {

bool PlcResultPublisher::begin() {
    const auto held = client_.readResultSequence();
    if (!held) return false;
    sequence_ = *held;  // continuing means a restart is still a visible change of RESULT_SEQ
    return publishNoResult(ResultStatus::None, 0);
}

bool PlcResultPublisher::publish(const core::LocatorResult& result, std::uint16_t scanId) {
    const std::uint16_t sequence = nextResultSequence(sequence_);
    if (!client_.writeResultBlock(encodeResultBlock(result, sequence, resultTimeNow(), scanId))) return false;
    sequence_ = sequence;
    return true;
}

bool PlcResultPublisher::publishNoResult(ResultStatus status, std::uint16_t scanId) {
    const std::uint16_t sequence = nextResultSequence(sequence_);
    if (!client_.writeResultBlock(encodeNoResult(status, sequence, resultTimeNow(), scanId))) return false;
    sequence_ = sequence;
    return true;
}

}  // namespace wltcl::hardware
