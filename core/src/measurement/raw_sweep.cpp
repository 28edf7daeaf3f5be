#include "wltcl/core/measurement/raw_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

// Interval speeds of the angle readings and the cruise speed (their median magnitude).
std::vector<bool> steadyIntervals(const std::vector<AngleSample>& angles, double tolerance) {
    std::vector<double> speeds;
    for (std::size_t j = 1; j < angles.size(); ++j) {
        const double dt = readingIntervalUs(angles[j - 1], angles[j]);
        speeds.push_back(dt > 0 ? (angles[j].phi - angles[j - 1].phi) / dt : 0.0);
    }
    std::vector<double> magnitudes;
    for (const double s : speeds) magnitudes.push_back(std::abs(s));
    std::vector<bool> steady(speeds.size(), true);
    if (magnitudes.empty()) return steady;
    std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<std::ptrdiff_t>(magnitudes.size() / 2),
                     magnitudes.end());
    const double cruise = magnitudes[magnitudes.size() / 2];
    if (cruise == 0.0) return steady;  // step-and-shoot: the platform stands still per line
    for (std::size_t j = 0; j < speeds.size(); ++j)
        steady[j] = std::abs(std::abs(speeds[j]) - cruise) <= tolerance * cruise;
    return steady;
}

}  // namespace

std::array<RawSweep, 2> splitSweepHalves(const RawSweep& sweep, const AssemblySettings& settings) {
    std::array<RawSweep, 2> halves;
    if (sweep.angles.empty()) return halves;
    const auto [lowest, highest] = std::minmax_element(sweep.angles.begin(), sweep.angles.end(),
                                                       [](const AngleSample& a, const AngleSample& b) { return a.phi < b.phi; });
    const double middle = 0.5 * (lowest->phi + highest->phi);
    const std::vector<double> phi = interpolateAngles(sweep, settings);
    for (auto& half : halves) half.angles = sweep.angles;
    for (std::size_t i = 0; i < sweep.samples.size(); ++i)
        if (!std::isnan(phi[i])) halves[phi[i] < middle ? 0 : 1].samples.push_back(sweep.samples[i]);
    return halves;
}

std::uint64_t SensorClockUnwrapper::unwrap(std::uint32_t counter) {
    // A step backwards by more than half the range is a roll-over, not a reordered packet.
    if (started_ && counter < last_ && last_ - counter > 0x80000000u) ++wraps_;
    started_ = true;
    last_ = counter;
    return (wraps_ << 32) | counter;
}

std::vector<double> interpolateAngles(const RawSweep& sweep, const AssemblySettings& settings) {
    const auto& angles = sweep.angles;
    std::vector<double> phi(sweep.samples.size(), std::numeric_limits<double>::quiet_NaN());
    if (angles.size() < 2) return phi;
    const std::vector<bool> steady = steadyIntervals(angles, settings.speedTolerance);
    // Lines touching an unsteady interval are dropped whole.
    std::vector<std::uint32_t> unsteadyLines;
    std::size_t j = 0;
    for (std::size_t i = 0; i < sweep.samples.size(); ++i) {
        const std::uint64_t t = sweep.samples[i].timeUs;
        if (t < angles.front().timeUs || t > angles.back().timeUs) continue;
        while (j + 2 < angles.size() && angles[j + 1].timeUs < t) ++j;
        const double span = static_cast<double>(angles[j + 1].timeUs - angles[j].timeUs);
        const double f = span > 0 ? static_cast<double>(t - angles[j].timeUs) / span : 0.0;
        phi[i] = angles[j].phi + f * (angles[j + 1].phi - angles[j].phi);
        if (!steady[j]) unsteadyLines.push_back(sweep.samples[i].line);
    }
    std::sort(unsteadyLines.begin(), unsteadyLines.end());
    for (std::size_t i = 0; i < sweep.samples.size(); ++i)
        if (std::binary_search(unsteadyLines.begin(), unsteadyLines.end(), sweep.samples[i].line))
            phi[i] = std::numeric_limits<double>::quiet_NaN();
    return phi;
}

Cloud assembleSweep(const RawSweep& sweep, const LidarMounting& mounting, const AssemblySettings& settings) {
    const std::vector<double> phi = interpolateAngles(sweep, settings);
    const Eigen::Matrix3d rotation = mounting.rotationMatrix();
    Cloud cloud;
    cloud.reserve(sweep.samples.size());
    for (std::size_t i = 0; i < sweep.samples.size(); ++i) {
        const RawSample& s = sweep.samples[i];
        if (std::isnan(phi[i]) || s.range < settings.minimumRange) continue;
        const Eigen::Vector3d p = platformRotation(phi[i]) * (rotation * lidarPoint(s.range, s.theta) + mounting.translation);
        Point point;
        point.getVector3fMap() = p.cast<float>();
        point.intensity = s.intensity;
        cloud.push_back(point);
    }
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    cloud.height = 1;
    return cloud;
}

}  // namespace wltcl::core
