#include "wltcl/core/measurement/clock_mapper.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace wltcl::core {
namespace {

constexpr std::size_t kKeptMinima = 32;
// A window whose smallest delay lies this far above the clocks' line came late as a whole.
constexpr double kLateWindowUs = 2000.0;
constexpr int kEnvelopePasses = 3;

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
    // Least-squares line through the window minima, then again through those on its lower
    // envelope: a delay only ever adds, so a window in which every packet came late (the PC
    // starved for seconds) lies above the line and says nothing about the clocks.
    std::vector<bool> used(minima_.size(), true);
    for (int pass = 0; pass < kEnvelopePasses; ++pass) {
        double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (std::size_t i = 0; i < minima_.size(); ++i) {
            if (!used[i]) continue;
            const double x = static_cast<double>(minima_[i].deviceUs - reference_);
            n += 1;
            sx += x;
            sy += minima_[i].offsetUs;
            sxx += x * x;
            sxy += x * minima_[i].offsetUs;
        }
        const double denominator = n * sxx - sx * sx;
        drift_ = n >= 2 && denominator > 0 ? (n * sxy - sx * sy) / denominator : 0.0;
        offset_ = (sy - drift_ * sx) / n;
        std::size_t kept = 0;
        bool dropped = false;
        for (std::size_t i = 0; i < minima_.size(); ++i) {
            const double residual = minima_[i].offsetUs - offset_ - drift_ * static_cast<double>(minima_[i].deviceUs - reference_);
            const bool late = residual > kLateWindowUs;
            dropped |= used[i] && late;
            used[i] = used[i] && !late;
            kept += used[i];
        }
        if (!dropped || kept < 2) break;
    }
}

std::uint64_t ClockMapper::toPc(std::uint64_t deviceUs) const {
    const double x = static_cast<double>(deviceUs) - static_cast<double>(reference_);
    return static_cast<std::uint64_t>(std::llround(static_cast<double>(deviceUs) + offset_ + drift_ * x));
}

}  // namespace wltcl::core
