#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "wltcl/core/common/progress.h"
#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/world_frame/board_detail_plan.h"
#include "wltcl/core/world_frame/locate_sweep_plan.h"
#include "wltcl/hardware/common/pc_clock.h"
#include "wltcl/hardware/plc/plc_client.h"

namespace wltcl::hardware {

// What the platform must do for one sweep. The speed is platform step x scan frequency
// (0.3 deg x 25 Hz = 7.5 deg/s for the paper's set-up).
struct SweepPlan {
    std::int32_t startMdeg = 0;
    std::int32_t endMdeg = 180'000;
    std::int32_t speedMdps = 7'500;
    std::int32_t accelerationMdps2 = 30'000;
    std::chrono::milliseconds pollInterval{50};
    std::chrono::milliseconds timeoutMargin{3'000};

    // Span over speed, both ramps and the margin (hardware-interface.md 3.5 step 6).
    std::chrono::milliseconds timeout() const;
};

// The plan narrowed to the Locate truck plan's window, at its speed and ramps.
SweepPlan followingLocatePlan(const SweepPlan& plan, const core::LocateSweepPlan& located);

// The plan set to sweep a window of platform angles, its ends rounded outwards.
SweepPlan coveringWindow(const SweepPlan& plan, const core::PlatformWindow& window);
// The plan narrowed to its overlap with the window (an operator's limits stay); unchanged when they
// do not overlap.
SweepPlan narrowedTo(const SweepPlan& plan, const core::PlatformWindow& window);

struct PlatformSweepResult {
    bool completed = false;
    bool cancelled = false;
    PlcError error;                          // why it did not complete
    std::uint32_t sweepId = 0;               // SWEEP_ID of this sweep; the result's SCAN_ID
    std::vector<core::AngleSample> angles;   // on the PC clock, in time order
};

// Steps 1, 3, 5 and 6 of the sweep sequence (hardware-interface.md 3.5) on a connected client:
// require a ready platform, move to the start angle, start the sweep, record every
// (ACT_ANGLE, ANGLE_TIME) reading mapped to the PC clock, wait for SWEEP_DONE. On timeout, cancel
// or a lost PLC it sends STOP (when the link still allows) and reports why. `beforeStart` runs
// once the platform is in position, so the caller starts the LiDAR capture and invalidates
// the published result there; `onAngle` sees each reading as it arrives, for streaming assembly.
PlatformSweepResult runPlatformSweep(PlcClient& plc, const SweepPlan& plan, core::Progress& progress,
                                     const std::function<void()>& beforeStart = {},
                                     const std::function<void(const core::AngleSample&)>& onAngle = {});

}  // namespace wltcl::hardware
