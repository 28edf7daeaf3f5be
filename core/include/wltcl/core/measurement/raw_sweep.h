#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/measurement/measurement_model.h"

namespace wltcl::core {

// One LiDAR return as received: kept raw so that a new calibration can be applied offline.
struct RawSample {
    std::uint64_t timeUs = 0;   // PC clock (sensor clock already unwrapped and mapped)
    float theta = 0.0f;         // LiDAR azimuth, radians
    float range = 0.0f;         // metres; 0 = no return
    std::uint8_t intensity = 0; // RSSI
    std::uint32_t line = 0;     // scan-line id
};

// A platform angle reading from the PLC, on the same PC clock.
struct AngleSample {
    std::uint64_t timeUs = 0;
    double phi = 0.0;               // radians
    std::uint64_t deviceTimeUs = 0; // the PLC's own time of the reading; 0 = not known
};

// Microseconds between two readings, for the platform speed: on the PLC's own clock when both
// carry it, since the mapping to the PC clock moves by milliseconds as it learns the link's
// delay, which would read as a change of speed; else on the PC clock.
inline double readingIntervalUs(const AngleSample& from, const AngleSample& to) {
    if (from.deviceTimeUs != 0 && to.deviceTimeUs != 0)
        return static_cast<double>(to.deviceTimeUs) - static_cast<double>(from.deviceTimeUs);
    return static_cast<double>(to.timeUs) - static_cast<double>(from.timeUs);
}

struct RawSweep {
    std::vector<RawSample> samples;      // in time order
    std::vector<AngleSample> angles;     // in time order
};

struct AssemblySettings {
    // A line is kept only while the platform turns within this fraction of its cruise speed;
    // lines taken while it accelerates or brakes would smear the cloud (calibration.md 2).
    double speedTolerance = 0.05;
    double minimumRange = 0.05;
};

// The sweep as a cloud in the platform frame: every point gets its own platform angle,
// interpolated over time between the angle samples (never one angle per line). Samples outside
// the angle samples' time span, without a return, or on lines taken while the platform
// accelerated are dropped.
Cloud assembleSweep(const RawSweep& sweep, const LidarMounting& mounting, const AssemblySettings& settings = {});

// Per-point platform angles as assembleSweep uses them (NaN where a sample is dropped).
std::vector<double> interpolateAngles(const RawSweep& sweep, const AssemblySettings& settings = {});

// The sweep's two halves by platform angle (below and from the middle of the swept span), for
// the calibration report: an uncalibrated board seen in both halves lies in two places.
std::array<RawSweep, 2> splitSweepHalves(const RawSweep& sweep, const AssemblySettings& settings = {});

// Unwraps a 32-bit microsecond counter (it rolls over every 71.6 minutes) into 64 bits.
class SensorClockUnwrapper {
public:
    std::uint64_t unwrap(std::uint32_t counter);

private:
    bool started_ = false;
    std::uint32_t last_ = 0;
    std::uint64_t wraps_ = 0;
};

}  // namespace wltcl::core
