#pragma once

#include <cstdint>
#include <deque>

namespace wltcl::core {

// Maps a device clock (the LiDAR's microseconds, the PLC's milliseconds, unwrapped) to the PC
// clock: t_pc = t_device + offset + drift * (t_device - t0) (calibration.md section 2). Network
// and scheduling delays only ever add latency, so the offset is the running minimum of
// (PC receive time - device time) over a window; the drift comes from a slow linear fit of those
// minima.
class ClockMapper {
public:
    explicit ClockMapper(std::uint64_t windowUs = 2'000'000) : windowUs_(windowUs) {}

    // One observation: a packet stamped `deviceUs` arrived at `pcUs`.
    void observe(std::uint64_t deviceUs, std::uint64_t pcUs);
    std::uint64_t toPc(std::uint64_t deviceUs) const;
    bool ready() const { return !minima_.empty(); }
    double driftPpm() const { return drift_ * 1e6; }

private:
    struct Minimum {
        std::uint64_t deviceUs;
        double offsetUs;
    };
    void refit();

    std::uint64_t windowUs_;
    std::deque<Minimum> window_;        // observations of the current window
    std::deque<Minimum> minima_;        // one minimum per finished window, last 32
    std::uint64_t windowStart_ = 0;
    bool started_ = false;
    double offset_ = 0.0, drift_ = 0.0;
    std::uint64_t reference_ = 0;
};

}  // namespace wltcl::core
