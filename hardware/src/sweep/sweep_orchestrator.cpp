#include "wltcl/hardware/sweep/sweep_orchestrator.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

#include "wltcl/core/measurement/sweep_assembler.h"
#include "wltcl/core/common/stopwatch.h"

namespace wltcl::hardware {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kRadiansPerDegree = M_PI / 180.0;
constexpr double kHomingShare = 0.05, kSweepShare = 0.9;  // of the progress bar
// The LiDAR sends a packet every 5.3 ms and the receiver emits one packet late: wait for two
// more before closing the cloud.
constexpr auto kLastPacketsWait = std::chrono::milliseconds(15);

// Passes progress on, scaled into the job's share, and turns a silent LiDAR into a stop request,
// because the platform sweep stops on a cancel request at its next poll.
class SweepWatch final : public core::Progress {
public:
    SweepWatch(core::Progress& outer, const LakibeamReceiver& lidar, std::chrono::milliseconds limit)
        : outer_(outer), lidar_(lidar), limitUs_(static_cast<std::uint64_t>(limit.count()) * 1000) {}

    void arm(std::uint64_t sinceUs) { armedUs_ = sinceUs; }
    void disarm() { armedUs_ = 0; }
    void setShare(double offset, double scale) { offset_ = offset, scale_ = scale; }
    void report(double fraction, std::string_view stage) override { outer_.report(offset_ + scale_ * fraction, stage); }
    bool cancelRequested() const override { return outer_.cancelRequested() || lidarSilent(); }

    bool lidarSilent() const {
        if (silent_) return true;
        const std::uint64_t armed = armedUs_;
        if (armed == 0) return false;
        const std::uint64_t heard = std::max(lidar_.lastPacketPcUs(), armed);
        const std::uint64_t now = pcClockMicroseconds();
        if (now > heard && now - heard > limitUs_) silent_ = true;
        return silent_;
    }

private:
    core::Progress& outer_;
    const LakibeamReceiver& lidar_;
    std::uint64_t limitUs_;
    std::atomic<std::uint64_t> armedUs_{0};
    mutable std::atomic<bool> silent_{false};
    double offset_ = 0.0, scale_ = 1.0;
};

// Moves the receiver's points into the assembler as raw samples on the PC clock.
class LidarFeed {
public:
    LidarFeed(LakibeamReceiver& lidar, core::SweepAssembler& assembler) : lidar_(lidar), assembler_(assembler) {}
    // However the sweep ends, the receiver stops keeping points until the next one.
    ~LidarFeed() { lidar_.setQueueing(false); }
    LidarFeed(const LidarFeed&) = delete;
    LidarFeed& operator=(const LidarFeed&) = delete;

    void startAt(std::uint64_t pcUs) {
        lidar_.setQueueing(false);  // whatever came before the sweep belongs to no sweep
        lidar_.setQueueing(true);
        startUs_ = lastUs_ = pcUs;
    }
    void drain() {
        const std::vector<LidarPoint> points = lidar_.takePoints();
        std::vector<core::RawSample> samples;
        samples.reserve(points.size());
        for (const LidarPoint& point : points) {
            if (point.pcTimeUs < startUs_) continue;
            // The clock mapping may still tighten its offset by a few microseconds; the
            // assembler needs time order, so a sample never goes back in time.
            lastUs_ = std::max(lastUs_ + 1, point.pcTimeUs);
            samples.push_back({lastUs_, static_cast<float>(point.azimuthDegrees * kRadiansPerDegree),
                               static_cast<float>(point.rangeMetres), point.rssi, point.revolution});
        }
        assembler_.addSamples(samples);
    }

private:
    LakibeamReceiver& lidar_;
    core::SweepAssembler& assembler_;
    std::uint64_t startUs_ = 0, lastUs_ = 0;
};

LidarDiagnostics diagnosticsSince(const LakibeamReceiver& lidar, const MsopDecoder::Statistics& before, std::uint64_t droppedBefore) {
    const MsopDecoder::Statistics now = lidar.statistics();
    return {now.packets - before.packets, now.malformed - before.malformed, now.lostPackets - before.lostPackets,
            now.outOfOrder - before.outOfOrder, lidar.droppedPoints() - droppedBefore};
}

// The operator's words for a client error: a lost link is not a misconfigured PLC.
std::string plcFailure(const PlcError& error, const std::string& during = {}) {
    const std::string when = during.empty() ? "" : " " + during;
    switch (error.kind) {
        case PlcErrorKind::Link: return "PLC lost" + when + ": " + error.message;
        case PlcErrorKind::Protocol:
        case PlcErrorKind::Configuration: return "PLC configuration fault" + when + ": " + error.message;
        default: return error.message;
    }
}

// A platform still moving from an aborted sweep (the PC lost the link before it could stop it)
// must stand still before a new sweep: STOP, then wait.
bool standStill(PlcClient& plc, const SweepPlan& plan, std::string& problem) {
    auto status = plc.poll();
    for (int polls = 0; status && (status->has(plc::kMoving) || status->has(plc::kSweepActive)); ++polls) {
        // A refused STOP leaves the platform moving: that is a fault, never a platform at rest.
        if (polls == 0 && !plc.send(plc::Command::Stop))
            return problem = plcFailure(plc.lastError(), "stopping the moving platform") +
                             "; the platform state is unknown",
                   false;
        if (polls > 200) return problem = "the platform does not stop", false;
        std::this_thread::sleep_for(plan.pollInterval);
        status = plc.poll();
    }
    // Without a reading nobody knows whether the platform is at rest.
    if (!status) return problem = plcFailure(plc.lastError()) + "; the platform state is unknown", false;
    return true;
}

}  // namespace

const char* toString(SweepState state) {
    switch (state) {
        case SweepState::Idle: return "idle";
        case SweepState::Homing: return "homing";
        case SweepState::Sweeping: return "sweeping";
        case SweepState::Assembling: return "assembling";
        case SweepState::Done: return "done";
        case SweepState::Fault: return "fault";
        case SweepState::Cancelled: return "cancelled";
    }
    return "unknown";
}

bool platformTurnedUnsteadily(const SweepPlan& plan, std::size_t linesKept, std::size_t linesOffSpeed) {
    // Each ramp lasts v / a and the cruise span / v, so the ramps' lines are 2 v^2 / (a span)
    // of the kept ones (8 % at 30 deg/s, 2 % at 7.5 deg/s).
    const double speed = std::abs(static_cast<double>(plan.speedMdps));
    const double acceleration = std::abs(static_cast<double>(plan.accelerationMdps2));
    const double span = std::abs(static_cast<double>(plan.endMdeg) - static_cast<double>(plan.startMdeg));
    const double rampShare = acceleration > 0.0 && span > 0.0 ? 2.0 * speed * speed / (acceleration * span) : 0.0;
    const double allowed = 1.5 * rampShare * static_cast<double>(linesKept) + 0.05 * static_cast<double>(linesKept) + 5.0;
    return static_cast<double>(linesOffSpeed) > allowed;
}

SweepOrchestrator::SweepOrchestrator(LakibeamReceiver& lidar, ScanSettings settings, StateListener listener)
    : lidar_(lidar), settings_(std::move(settings)), listener_(std::move(listener)) {}

void SweepOrchestrator::enter(SweepState state, const std::string& detail) {
    if (listener_) listener_(state, detail);
}

bool SweepOrchestrator::home(PlcClient& plc, core::Progress& progress, ScanOutcome& outcome) {
    const auto fail = [&](SweepState state, const std::string& reason) {
        outcome.state = state;
        outcome.reason = reason;
        return false;
    };
    std::string problem;
    if (!standStill(plc, settings_.plan, problem)) return fail(SweepState::Fault, problem);
    auto status = plc.poll();
    if (!status) return fail(SweepState::Fault, plcFailure(plc.lastError()));
    if (status->has(plc::kHomed) && status->has(plc::kEnabled)) return true;
    if (!settings_.homeWhenNeeded) return fail(SweepState::Fault, "the platform is not homed and enabled");
    enter(SweepState::Homing);
    if (!status->has(plc::kEnabled) && !plc.send(plc::Command::Enable))
        return fail(SweepState::Fault, plcFailure(plc.lastError(), "enabling the drive"));
    if (status->has(plc::kHomed)) return true;
    progress.report(0.0, "Homing the platform");
    if (!plc.send(plc::Command::Home)) return fail(SweepState::Fault, plcFailure(plc.lastError(), "homing"));
    const auto deadline = Clock::now() + settings_.homingTimeout;
    while (true) {
        std::this_thread::sleep_for(settings_.plan.pollInterval);
        status = plc.poll();
        if (!status) return fail(SweepState::Fault, plcFailure(plc.lastError(), "while homing"));
        if (status->has(plc::kHomed) && !status->has(plc::kMoving)) return true;
        if (status->has(plc::kEstopActive)) return fail(SweepState::Fault, "emergency stop pressed while homing");
        if (status->has(plc::kFault)) return fail(SweepState::Fault, "drive fault while homing, code " + std::to_string(status->faultCode));
        const bool cancelled = progress.cancelRequested();
        if (cancelled || Clock::now() > deadline) {
            plc.send(plc::Command::Stop);
            return cancelled ? fail(SweepState::Cancelled, "cancelled by the operator")
                             : fail(SweepState::Fault, "homing did not finish within " +
                                                           std::to_string(settings_.homingTimeout.count()) + " ms; stopped");
        }
    }
}

ScanOutcome SweepOrchestrator::run(PlcClient& plc, core::Progress& progress, const std::function<void()>& beforeStart) {
    ScanOutcome outcome;
    const auto finishWith = [&](SweepState state, const std::string& reason) {
        outcome.state = state;
        outcome.reason = reason;
        enter(state, reason);
        return outcome;
    };
    SweepWatch watch(progress, lidar_, settings_.lidarSilenceLimit);
    watch.setShare(0.0, kHomingShare);
    if (!home(plc, watch, outcome)) return finishWith(outcome.state, outcome.reason);

    enter(SweepState::Sweeping);
    const MsopDecoder::Statistics statisticsBefore = lidar_.statistics();
    const std::uint64_t droppedBefore = lidar_.droppedPoints();
    core::SweepAssembler assembler(settings_.mounting, settings_.plan.speedMdps / 1000.0 * kRadiansPerDegree, settings_.assembly);
    LidarFeed feed(lidar_, assembler);
    watch.setShare(kHomingShare, kSweepShare);
    const auto startCapture = [&] {
        const std::uint64_t now = pcClockMicroseconds();
        feed.startAt(now);
        watch.arm(now);
        if (beforeStart) beforeStart();
    };
    const auto onAngle = [&](const core::AngleSample& angle) {
        assembler.addAngle(angle);
        feed.drain();
    };
    const PlatformSweepResult sweep = runPlatformSweep(plc, settings_.plan, watch, startCapture, onAngle);
    watch.disarm();
    outcome.sweepId = sweep.sweepId;
    outcome.lidar = diagnosticsSince(lidar_, statisticsBefore, droppedBefore);
    if (!sweep.completed) {
        if (watch.lidarSilent()) {
            std::string why = "no LiDAR data for " + std::to_string(settings_.lidarSilenceLimit.count()) +
                              " ms during the sweep; stopped";
            // Packets that came, but not from the sensor's address: the address setting is wrong.
            if (const auto foreign = lidar_.foreignDatagrams(); foreign > 0)
                why += " (" + std::to_string(foreign) + " packets came from another address than the LiDAR's configured one)";
            return finishWith(SweepState::Fault, why);
        }
        if (sweep.cancelled) return finishWith(SweepState::Cancelled, sweep.error.message);
        return finishWith(SweepState::Fault, plcFailure(sweep.error));
    }

    outcome.sweepDone = std::chrono::steady_clock::now();
    enter(SweepState::Assembling);
    progress.report(kHomingShare + kSweepShare, "Assembling the cloud");
    const core::Stopwatch stopwatch;
    std::this_thread::sleep_for(kLastPacketsWait);
    feed.drain();
    outcome.cloud = assembler.finish();
    outcome.lastLineToCloudMs = stopwatch.totalMs();
    outcome.linesKept = assembler.linesKept();
    outcome.linesOffSpeed = assembler.linesOffSpeed();
    outcome.lines = assembler.keptLines();
    outcome.platformUnsteady = platformTurnedUnsteadily(settings_.plan, outcome.linesKept, outcome.linesOffSpeed);
    outcome.raw = assembler.takeRaw();
    outcome.lidar = diagnosticsSince(lidar_, statisticsBefore, droppedBefore);
    if (outcome.cloud.empty())
        return finishWith(SweepState::Fault, outcome.lidar.packets == 0 ? "the LiDAR sent nothing during the sweep"
                                                                        : "no LiDAR point fell within the sweep");
    progress.report(1.0, "Cloud assembled");
    outcome.state = SweepState::Done;
    enter(SweepState::Done, std::to_string(outcome.cloud.size()) + " points");
    return outcome;
}

}  // namespace wltcl::hardware
