#include "wltcl/core/world_frame/locate_sweep_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

constexpr double kRadians = M_PI / 180.0;

// Distance from the platform's rotation axis (its y axis, vertical) to the parking area's
// farthest corner.
double farthestFromAxis(const Site& site) {
    const Eigen::Isometry3d platformFromWorld = site.worldFromPlatform.inverse();
    const ParkingArea& area = site.parkingArea;
    double farthest = 0.0;
    for (const double x : {0.0, area.length})
        for (const double y : {0.0, area.width})
            for (const double z : {area.lowest, area.highest}) {
                const Eigen::Vector3d p = platformFromWorld * Eigen::Vector3d(x, y, z);
                farthest = std::max(farthest, std::hypot(p.x(), p.z()));
            }
    return farthest;
}

LocateSweepPlan planAt(const Site& site, const LidarMounting& mounting, double speed, const SweepDensity& density) {
    if (!(speed > 0.0) || !(density.scanFrequencyHz > 0.0) || !(density.accelerationDegreesPerSecond2 > 0.0))
        throw InputError("the sweep needs a positive speed, scan frequency and acceleration");
    LocateSweepPlan plan;
    plan.window = parkingAreaWindow(site, mounting);
    plan.farthestMetres = farthestFromAxis(site);
    plan.speedDegreesPerSecond = speed;
    plan.lineStepDegrees = speed / density.scanFrequencyHz;
    plan.lineSpacingMetres = plan.farthestMetres * plan.lineStepDegrees * kRadians;
    plan.accelerationDegreesPerSecond2 = std::max(density.accelerationDegreesPerSecond2, 4.0 * speed);
    plan.seconds = plan.window.span() / speed + 2.0 * speed / plan.accelerationDegreesPerSecond2;
    return plan;
}

}  // namespace

std::string LocateSweepPlan::summary() const {
    char text[160];
    std::snprintf(text, sizeof text, "sweep %.0f deg at %.1f deg/s, %.1f s (%.0f cm between lines %.1f m away)",
                  window.span(), speedDegreesPerSecond, seconds, 100.0 * lineSpacingMetres, farthestMetres);
    return text;
}

std::optional<SweepDensity> sweepDensityNamed(const std::string& name) {
    if (name == "fine") return SweepDensity::fine();
    if (name == "fast") return SweepDensity::fast();
    return std::nullopt;
}

LocateSweepPlan planLocateSweep(const Site& site, const LidarMounting& mounting, const SweepDensity& density) {
    if (!(density.lineSpacingMetres > 0.0)) throw InputError("the line spacing of a sweep must be positive");
    const double farthest = std::max(farthestFromAxis(site), 1.0);
    const double step = density.lineSpacingMetres / farthest / kRadians;
    const double speed = std::clamp(step * density.scanFrequencyHz, density.minimumSpeedDegreesPerSecond,
                                    density.maximumSpeedDegreesPerSecond);
    return planAt(site, mounting, speed, density);
}

LocateSweepPlan planLocateSweepAt(const Site& site, const LidarMounting& mounting, double speedDegreesPerSecond,
                                  const SweepDensity& density) {
    return planAt(site, mounting, speedDegreesPerSecond, density);
}

}  // namespace wltcl::core
