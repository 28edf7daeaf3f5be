#include "wltcl/hardware/sweep/board_detail_sweep.h"

#include <chrono>
#include <cmath>

namespace wltcl::hardware {
namespace {

// Puts the sensor's scan frequency back when the detail sweep ends, however it ends.
class FrequencyRestorer {
public:
    FrequencyRestorer(LakibeamConfigClient* client, int previous) : client_(client), previous_(previous) {}
    ~FrequencyRestorer() {
        if (client_ && previous_ > 0) client_->setScanFrequency(previous_);
    }
    FrequencyRestorer(const FrequencyRestorer&) = delete;
    FrequencyRestorer& operator=(const FrequencyRestorer&) = delete;

private:
    LakibeamConfigClient* client_;
    int previous_;
};

SweepPlan planFor(const core::PlatformWindow& window, const SweepPlan& base, int frequencyHz, double stepDegrees) {
    SweepPlan plan = coveringWindow(base, window);
    plan.speedMdps = static_cast<std::int32_t>(std::lround(stepDegrees * frequencyHz * 1000.0));
    return plan;
}

}  // namespace

BoardDetailOutcome sweepBoardsInDetail(PlcClient& plc, LakibeamReceiver& lidar, LakibeamConfigClient* lidarConfiguration,
                                       const std::vector<Eigen::AlignedBox3d>& boxes,
                                       const BoardDetailSettings& settings, core::Progress& progress,
                                       const SweepOrchestrator::StateListener& listener) {
    const auto start = std::chrono::steady_clock::now();
    BoardDetailOutcome outcome;
    outcome.windows = core::boardDetailWindows(boxes, settings.scan.mounting, settings.marginDegrees);
    int frequency = settings.scanFrequencyHz, previous = 0;
    if (lidarConfiguration) {
        const auto overview = lidarConfiguration->overview();
        if (!overview) {
            outcome.reason = "cannot read the LiDAR's configuration: " + lidarConfiguration->lastError().toStdString();
            return outcome;
        }
        previous = overview->scanFrequencyHz;
        if (previous != frequency && !lidarConfiguration->setScanFrequency(frequency)) {
            outcome.reason = "cannot set the LiDAR to " + std::to_string(frequency) +
                             " Hz: " + lidarConfiguration->lastError().toStdString();
            return outcome;
        }
    }
    const FrequencyRestorer restorer(previous != frequency ? lidarConfiguration : nullptr, previous);
    double done = 0.0, total = 0.0;
    for (const auto& window : outcome.windows) total += window.span();
    for (const auto& window : outcome.windows) {
        ScanSettings scan = settings.scan;
        scan.plan = planFor(window, settings.scan.plan, frequency, settings.stepDegrees);
        core::ProgressShare share(progress, done / total, window.span() / total);
        SweepOrchestrator orchestrator(lidar, scan, listener);
        const ScanOutcome swept = orchestrator.run(plc, share);
        if (swept.state != SweepState::Done) {
            char text[96];
            std::snprintf(text, sizeof text, "the detail sweep of %.1f-%.1f deg did not finish: ", window.startDegrees,
                          window.endDegrees);
            outcome.reason = text + swept.reason;
            break;
        }
        outcome.cloud += swept.cloud;
        ++outcome.windowsSwept;
        done += window.span();
    }
    outcome.completed = outcome.windowsSwept == outcome.windows.size();
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return outcome;
}

}  // namespace wltcl::hardware
