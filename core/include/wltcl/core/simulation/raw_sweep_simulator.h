#pragma once

#include <cstdint>

#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/simulation/ray_caster.h"
#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

// A sweep of the rotating LiDAR through the true measurement model, in the platform frame:
// ray origin Q(phi) t, direction Q(phi) R_w [sin theta, cos theta, 0]. The platform ramps up to
// speed, turns, and ramps down; the PLC's angle readings arrive every anglePeriodMs.
struct RawScanSettings {
    double thetaStartDegrees = 45.0, thetaEndDegrees = 315.0, thetaStepDegrees = 0.25;
    double scanFrequencyHz = 10.0;
    double startDegrees = 0.0, sweepDegrees = 360.0;
    double speedDegreesPerSecond = 7.5;
    double rampSeconds = 0.5;       // acceleration and braking
    double anglePeriodMs = 50.0;
    double rangeNoise = 0.010, rangeQuantisation = 0.001;
    double maximumRange = 25.0;
};

RawSweep simulateRawSweep(const RayCaster& caster, const TriangleMesh& platformFrameMesh,
                          const RawScanSettings& settings, const LidarMounting& truth, std::uint64_t seed);

// A calibration room: `boards` flat 1 x 1 m boards standing around the platform at 1.6-3.2 m,
// facing it with random yaw and tilt, in the platform frame (y up, the rotation axis).
// Boards that lie flat (normal along the axis) make a degenerate set, for tests.
TriangleMesh calibrationBoards(int boards, std::uint64_t seed, bool lyingFlat = false);

// Boxes of +-halfSize around each board's centre (part ids 1..boards), as an operator would draw
// them around the boards in the cloud assembled with zero parameters.
std::vector<SelectionRegion> boxesAroundBoards(const TriangleMesh& boards, int count, double halfSize = 0.75);

}  // namespace wltcl::core
