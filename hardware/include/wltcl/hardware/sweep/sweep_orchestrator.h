#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/common/progress.h"
#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/measurement/sweep_coverage.h"
#include "wltcl/hardware/lidar/lakibeam_receiver.h"
#include "wltcl/hardware/plc/platform_sweep.h"

namespace wltcl::hardware {

// The states of one scan, as the operator sees them.
enum class SweepState { Idle, Homing, Sweeping, Assembling, Done, Fault, Cancelled };
const char* toString(SweepState state);

struct ScanSettings {
    SweepPlan plan;
    core::LidarMounting mounting;                 // from the calibration
    core::AssemblySettings assembly;
    std::chrono::milliseconds lidarSilenceLimit{500};  // safety rule: silence aborts the sweep
    std::chrono::milliseconds homingTimeout{30'000};
    bool homeWhenNeeded = true;                   // enable and home the platform first when needed
};

struct LidarDiagnostics {
    std::uint64_t packets = 0, malformed = 0, lostPackets = 0, outOfOrder = 0, droppedPoints = 0;
};

// Whether `linesOffSpeed` lines off cruise speed, next to `linesKept` kept, are more than the
// two ramps (accelerate, brake) of the plan account for, with room for the odd line.
bool platformTurnedUnsteadily(const SweepPlan& plan, std::size_t linesKept, std::size_t linesOffSpeed);

struct ScanOutcome {
    SweepState state = SweepState::Idle;  // Done, Fault or Cancelled
    std::string reason;                   // why it is not Done, in words
    std::uint32_t sweepId = 0;
    core::RawSweep raw;                   // for re-assembly with a new calibration
    core::Cloud cloud;                    // platform frame
    LidarDiagnostics lidar;
    std::size_t linesKept = 0, linesOffSpeed = 0;  // the latter dropped: taken off cruise speed
    // More lines off cruise speed than the plan's two ramps explain: the platform does not turn
    // steadily, and the cloud is thinner than it should be (check the drive's speed control).
    bool platformUnsteady = false;
    double lastLineToCloudMs = 0.0;       // from SWEEP_DONE to the finished cloud
    std::chrono::steady_clock::time_point sweepDone{};  // when SWEEP_DONE came (the last line)
    std::vector<core::SweepLine> lines;   // the kept lines, for finding holes in the sweep
};

// One scan (hardware-interface.md 3.5): home when needed, then the platform sweep, with the
// LiDAR points and platform angles fed into the streaming SweepAssembler as they arrive, so the
// cloud is ready a moment after the last line. The sweep aborts (with STOP to the PLC) on
// cancel, a silent LiDAR, a lost PLC, E-stop or a fault, and says which in `reason`. Runs on the
// thread that owns the PLC client (a PlcLink job); every state change goes to the listener.
class SweepOrchestrator {
public:
    using StateListener = std::function<void(SweepState state, const std::string& detail)>;

    SweepOrchestrator(LakibeamReceiver& lidar, ScanSettings settings, StateListener listener = {});

    // `beforeStart` runs when the platform is in position, just before the sweep starts: the
    // place to invalidate a published result.
    ScanOutcome run(PlcClient& plc, core::Progress& progress, const std::function<void()>& beforeStart = {});

private:
    bool home(PlcClient& plc, core::Progress& progress, ScanOutcome& outcome);
    void enter(SweepState state, const std::string& detail = {});

    LakibeamReceiver& lidar_;
    ScanSettings settings_;
    StateListener listener_;
};

}  // namespace wltcl::hardware
