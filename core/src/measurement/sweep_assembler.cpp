#include "wltcl/core/measurement/sweep_assembler.h"

#include <cmath>

namespace wltcl::core {

SweepAssembler::SweepAssembler(LidarMounting mounting, double cruiseRadiansPerSecond, AssemblySettings settings)
    : mounting_(mounting), rotation_(mounting.rotationMatrix()), cruise_(std::abs(cruiseRadiansPerSecond) * 1e-6),
      settings_(settings) {}

void SweepAssembler::addAngle(const AngleSample& angle) {
    raw_.angles.push_back(angle);
    assembleReady();
}

void SweepAssembler::addSamples(const std::vector<RawSample>& samples) {
    raw_.samples.insert(raw_.samples.end(), samples.begin(), samples.end());
    assembleReady();
}

bool SweepAssembler::steadyAround(std::size_t j) const {
    const auto& a = raw_.angles;
    const double dt = readingIntervalUs(a[j], a[j + 1]);
    const double speed = dt > 0 ? std::abs(a[j + 1].phi - a[j].phi) / dt : 0.0;
    return cruise_ == 0.0 || std::abs(speed - cruise_) <= settings_.speedTolerance * cruise_;
}

void SweepAssembler::closeLine() {
    if (anyLine_ && !lineSteady_) cloud_.erase(cloud_.begin() + static_cast<std::ptrdiff_t>(lineStart_), cloud_.end());
    if (anyLine_) {
        if (lineSteady_ && !std::isnan(linePhi_)) keptLines_.push_back({linePhi_, lineSamples_, lineStart_});
        if (lineSteady_) ++linesKept_;
        else if (lineOffSpeed_) ++linesOffSpeed_;
        else ++linesOutside_;
    }
    lineStart_ = cloud_.size();
    lineSteady_ = true;
    lineOffSpeed_ = false;
    lineSamples_ = 0;
    linePhi_ = std::nan("");
}

void SweepAssembler::assembleReady() {
    const auto& angles = raw_.angles;
    if (angles.size() < 2) return;
    while (next_ < raw_.samples.size()) {
        const RawSample& s = raw_.samples[next_];
        if (s.timeUs > angles.back().timeUs) return;  // wait for the next reading
        if (!anyLine_ || s.line != line_) {
            closeLine();
            line_ = s.line;
            anyLine_ = true;
        }
        ++next_;
        ++lineSamples_;
        if (s.timeUs < angles.front().timeUs) {
            lineSteady_ = false;
            continue;
        }
        while (interval_ + 2 < angles.size() && angles[interval_ + 1].timeUs < s.timeUs) ++interval_;
        if (!steadyAround(interval_)) {
            lineSteady_ = false;
            lineOffSpeed_ = true;
        }
        const auto& a = angles[interval_];
        const auto& b = angles[interval_ + 1];
        const double span = static_cast<double>(b.timeUs - a.timeUs);
        const double phi = a.phi + (span > 0 ? static_cast<double>(s.timeUs - a.timeUs) / span : 0.0) * (b.phi - a.phi);
        if (std::isnan(linePhi_)) linePhi_ = phi;
        if (s.range < settings_.minimumRange) continue;
        Point point;
        point.getVector3fMap() = (platformRotation(phi) * (rotation_ * lidarPoint(s.range, s.theta) + mounting_.translation)).cast<float>();
        point.intensity = s.intensity;
        cloud_.push_back(point);
    }
}

Cloud SweepAssembler::finish() {
    closeLine();
    cloud_.width = static_cast<std::uint32_t>(cloud_.size());
    cloud_.height = 1;
    Cloud finished;
    finished.swap(cloud_);
    return finished;
}

}  // namespace wltcl::core
