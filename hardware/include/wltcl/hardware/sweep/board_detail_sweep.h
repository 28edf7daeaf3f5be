#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/common/progress.h"
#include "wltcl/core/world_frame/board_detail_plan.h"
#include "wltcl/hardware/lidar/lakibeam_config.h"
#include "wltcl/hardware/sweep/sweep_orchestrator.h"

namespace wltcl::hardware {

struct BoardDetailSettings {
    ScanSettings scan;              // mounting, assembly, safety limits; the plan is made per window
    int scanFrequencyHz = 10;       // the Lakibeam's finest resolution: 0.01 deg/Hz x 10 Hz = 0.1 deg
    double stepDegrees = 0.1;       // platform turn per scan line: speed = step x frequency (1 deg/s)
    double marginDegrees = 0.5;     // beyond each box's platform angles
};

struct BoardDetailOutcome {
    bool completed = false;
    std::string reason;                          // why not, in words
    std::vector<core::PlatformWindow> windows;   // the plan
    std::size_t windowsSwept = 0;
    core::Cloud cloud;                           // platform frame, every window accumulated
    double seconds = 0.0;                        // the whole detail sweep
};

// The board detail sweep of the site step (issue 13): with the sensor switched to its finest
// resolution, the platform sweeps slowly across only the platform angles whose scan planes cross
// the boxes the engineer drew around the boards, one window after another, and the clouds are
// accumulated for the reflector fit. The sensor's scan frequency is put back afterwards, whether
// the sweep completed or not. Without a configuration client the sensor is left as it is and
// the speed follows its current frequency. Runs on the thread that owns the PLC client.
BoardDetailOutcome sweepBoardsInDetail(PlcClient& plc, LakibeamReceiver& lidar, LakibeamConfigClient* lidarConfiguration,
                                       const std::vector<Eigen::AlignedBox3d>& boxes,
                                       const BoardDetailSettings& settings, core::Progress& progress,
                                       const SweepOrchestrator::StateListener& listener = {});

}  // namespace wltcl::hardware
