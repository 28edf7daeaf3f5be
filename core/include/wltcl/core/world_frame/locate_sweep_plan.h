#pragma once

#include <optional>
#include <string>

#include "wltcl/core/measurement/measurement_model.h"
#include "wltcl/core/world_frame/board_detail_plan.h"
#include "wltcl/core/world_frame/site_file.h"

namespace wltcl::core {

// How densely Locate truck must sweep: metres between neighbouring scan lines at the parking
// area's corner farthest from the platform axis. The platform turns about the vertical axis
// through the scanner, so lines lie (horizontal distance) x (platform step) apart, and the step
// is the speed over the LiDAR's scan frequency. Measured in docs/benchmarks.md ("Line spacing"):
// on wide development trucks every result right at the paper's 0.3 deg stayed right up to 6 cm
// at the compartment's far corner, 90 % of them at 6-8 cm with the rest withheld, not wrong;
// beyond 8 cm the first wrong results appear (1 of 83 at 8-10 cm).
struct SweepDensity {
    double lineSpacingMetres = 0.06;
    double scanFrequencyHz = 25.0;
    double minimumSpeedDegreesPerSecond = 2.0;
    double maximumSpeedDegreesPerSecond = 30.0;
    // The ramps: at least this, and at least a quarter-second ramp to the speed.
    double accelerationDegreesPerSecond2 = 30.0;

    static SweepDensity fine() { return {}; }
    static SweepDensity fast() {
        SweepDensity density;
        density.lineSpacingMetres = 0.08;
        return density;
    }
};

// "fine" or "fast"; nullopt for any other name.
std::optional<SweepDensity> sweepDensityNamed(const std::string& name);

// The Locate truck sweep the site needs (issue 14): the window of parkingAreaWindow, swept at
// the fastest speed that keeps the density.
struct LocateSweepPlan {
    PlatformWindow window;
    double farthestMetres = 0.0;        // from the platform axis to the area's farthest corner
    double speedDegreesPerSecond = 0.0;
    double lineStepDegrees = 0.0;       // platform degrees between scan lines
    double lineSpacingMetres = 0.0;     // at the farthest corner, at that speed
    double accelerationDegreesPerSecond2 = 0.0;
    double seconds = 0.0;               // the window at speed plus both ramps
    // "sweep 132 deg at 14.0 deg/s, 9.4 s (6 cm between lines 17.2 m away)", for logs and JSON.
    std::string summary() const;
};

LocateSweepPlan planLocateSweep(const Site& site, const LidarMounting& mounting, const SweepDensity& density);

// The same plan at a speed the operator chose.
LocateSweepPlan planLocateSweepAt(const Site& site, const LidarMounting& mounting, double speedDegreesPerSecond,
                                  const SweepDensity& density);

}  // namespace wltcl::core
