#pragma once

#include <cstdint>

namespace wltcl::hardware {

// The PC's monotonic microsecond clock. LiDAR samples and platform angle readings are both
// mapped onto it, so that every point can be given the platform angle at its own time.
std::uint64_t pcClockMicroseconds();

}  // namespace wltcl::hardware
