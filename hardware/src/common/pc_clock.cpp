#include "wltcl/hardware/common/pc_clock.h"

#include <chrono>

namespace wltcl::hardware {

std::uint64_t pcClockMicroseconds() {
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch()).count());
}

}  // namespace wltcl::hardware
