#include "wltcl/core/measurement/clock_mapper.h"

#include <algorithm>
#include <cmath>

namespace wltcl::core {
namespace {

constexpr std::size_t kKeptMinima = 32;

}  // namespace

void ClockMapper::observe(std::uint64_t deviceUs, std::uint64_t pcUs) {
    const double offset = static_cast<double>(pcUs) - static_cast<double>(deviceUs);
    if (!started_) {
        started_ = true;
        windowStart_ = deviceUs;
        reference_ = deviceUs;
    }
    window_.push_back({deviceUs, offset});
    // Usable at once (the smallest delay so far), refined as windows complete.
    if (minima_.empty()) offset_ = window_.size() == 1 ? offset : std::min(offset_, offset);
    if (deviceUs - windowStart_ < windowUs_) return;
    const auto lowest = std::min_element(window_.begin(), window_.end(),
                                         [](const Minimum& a, const Minimum& b) { return a.offsetUs < b.offsetUs; });
    minima_.push_back(*lowest);
    if (minima_.size() > kKeptMinima) minima_.pop_front();
    window_.clear();
    windowStart_ = deviceUs;
    refit();
}

void ClockMapper::refit() {
    // Least-squares line through the window minima: offset at the reference time and drift.
    const double n = static_cast<double>(minima_.size());
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& m : minima_) {
        const double x = static_cast<double>(m.deviceUs - reference_);
        sx += x;
        sy += m.offsetUs;
        sxx += x * x;
        sxy += x * m.offsetUs;
    }
    const double denominator = n * sxx - sx * sx;
    drift_ = minima_.size() >= 2 && denominator > 0 ? (n * sxy - sx * sy) / denominator : 0.0;
    offset_ = (sy - drift_ * sx) / n;
}

std::uint64_t ClockMapper::toPc(std::uint64_t deviceUs) const {
    const double x = static_cast<double>(deviceUs) - static_cast<double>(reference_);
    return static_cast<std::uint64_t>(std::llround(static_cast<double>(deviceUs) + offset_ + drift_ * x));
}

}  // namespace wltcl::core
