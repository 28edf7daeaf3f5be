#include "wltcl/hardware/plc/platform_sweep.h"

#include <algorithm>
#include <cmath>
#include <thread>


namespace wltcl::hardware {
namespace {

using namespace plc;
using Clock = std::chrono::steady_clock;

constexpr double kRadiansPerMilliDegree = M_PI / 180'000.0;
constexpr std::int32_t kPositionToleranceMdeg = 10;
constexpr std::int32_t kMinimumPositioningSpeedMdps = 30'000;

std::chrono::milliseconds travelTime(std::int64_t spanMdeg, std::int64_t speedMdps, std::int64_t accelerationMdps2) {
    const double seconds = static_cast<double>(std::llabs(spanMdeg)) / static_cast<double>(std::max<std::int64_t>(speedMdps, 1)) +
                           2.0 * static_cast<double>(speedMdps) / static_cast<double>(std::max<std::int64_t>(accelerationMdps2, 1));
    return std::chrono::milliseconds(static_cast<long long>(std::ceil(seconds * 1000.0)));
}

std::string missingForMotion(const PlcStatus& status) {
    std::string missing;
    const auto need = [&](bool ok, const std::string& what) {
        if (!ok) missing += (missing.empty() ? "" : ", ") + what;
    };
    need(status.protocolVersion == kProtocolVersion, "register map 1.0");
    need(status.has(kReady), "ready");
    need(status.has(kEnabled), "drive enabled");
    need(status.has(kHomed), "homed");
    need(status.has(kRemoteEnabled), "remote control enabled");
    need(!status.has(kFault), "no fault (active code " + std::to_string(status.faultCode) + ")");
    need(!status.has(kPcCommLost), "PC heartbeat not lost (send RESET_FAULT)");
    return missing;
}

std::string abortReason(const PlcStatus& status) {
    if (status.has(kEstopActive)) return "emergency stop pressed";
    if (status.has(kPcCommLost)) return "the PLC lost the PC heartbeat";
    if (status.has(kFault)) return "drive fault, code " + std::to_string(status.faultCode);
    return "the PLC ended the sweep before its end angle";
}

// Keeps the PLC readings strictly in time order; the client has mapped them to the PC clock with
// the mapping it keeps across sweeps.
class AngleRecorder {
public:
    explicit AngleRecorder(const std::function<void(const core::AngleSample&)>& onAngle) : onAngle_(onAngle) {}

    void record(const PlcStatus& status, std::vector<core::AngleSample>& angles) {
        const core::AngleSample sample{status.angleTimePcUs, status.angleMdeg * kRadiansPerMilliDegree, status.angleTimeUs};
        // The same latch read twice (or the mapping moved back past it): keep time order.
        if (!angles.empty() && (sample.deviceTimeUs <= angles.back().deviceTimeUs || sample.timeUs <= angles.back().timeUs)) return;
        angles.push_back(sample);
        if (onAngle_) onAngle_(sample);
    }

private:
    const std::function<void(const core::AngleSample&)>& onAngle_;
};

class SweepRun {
public:
    SweepRun(PlcClient& plc, const SweepPlan& plan, core::Progress& progress) : plc_(plc), plan_(plan), progress_(progress) {}

    bool fail(PlcErrorKind kind, const std::string& message) {
        result.error = {kind, message};
        return false;
    }
    bool failFromClient() { return fail(plc_.lastError().kind, plc_.lastError().message); }

    // Polls until `done` holds; a false return has set the error.
    template <typename Done>
    bool pollUntil(Done done, std::chrono::milliseconds timeout, const std::function<void(const PlcStatus&)>& each = {}) {
        const auto deadline = Clock::now() + timeout;
        while (true) {
            const auto status = plc_.poll();
            if (!status) return failFromClient();
            if (each) each(*status);
            if (done(*status)) return true;
            if (status->has(kFault) || status->has(kPcCommLost)) return stopAnd(PlcErrorKind::Aborted, abortReason(*status));
            if (const std::string why = silentPlc(*status); !why.empty()) return stopAnd(PlcErrorKind::Aborted, why);
            if (progress_.cancelRequested()) {
                result.cancelled = true;
                return stopAnd(PlcErrorKind::None, "cancelled by the operator");
            }
            if (Clock::now() > deadline) return stopAnd(PlcErrorKind::SweepTimeout, timeoutMessage(timeout));
            std::this_thread::sleep_for(plan_.pollInterval);
        }
    }

    // hardware-interface.md 3.6: PLC_ALIVE counts while the PLC program runs, and HB_ECHO follows
    // our PC_HEARTBEAT while it reads us. A frozen program still answers Modbus with its last
    // status, which would keep a sweep "active" until its timeout; a PLC that stops reading us
    // moves the platform with nobody watching. Either ends the sweep, said in words.
    std::string silentPlc(const PlcStatus& status) {
        const auto now = Clock::now();
        if (!watching_ || status.plcAlive != lastAlive_) aliveSince_ = now;
        if (!watching_ || status.heartbeatEcho != lastEcho_) echoSince_ = now;
        watching_ = true;
        lastAlive_ = status.plcAlive;
        lastEcho_ = status.heartbeatEcho;
        const auto frozenFor = [&](Clock::time_point since) {
            return std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(now - since).count());
        };
        if (now - aliveSince_ > kSilenceLimit)
            return "PLC_ALIVE has not changed for " + frozenFor(aliveSince_) + " ms: the PLC program is not running";
        if (now - echoSince_ > kSilenceLimit)
            return "HB_ECHO has not followed the PC heartbeat for " + frozenFor(echoSince_) +
                   " ms: the PLC is not reading the PC";
        return {};
    }

    bool stopAnd(PlcErrorKind kind, const std::string& message) {
        const bool stopped = plc_.connected() && plc_.send(Command::Stop);
        return fail(kind, stopped ? message : message + kStopUnconfirmed);
    }

    // A motion command that was refused or not acknowledged may still have started a move: STOP
    // it, and say so when even the STOP is not confirmed.
    bool stopAfterFailedCommand() {
        const PlcError error = plc_.lastError();
        return stopAnd(error.kind, error.message);
    }

    static constexpr const char* kStopUnconfirmed =
        "; STOP was not acknowledged either: the platform state is unknown, check it before the next sweep";

    static std::string timeoutMessage(std::chrono::milliseconds timeout) {
        return "the platform did not finish within " + std::to_string(timeout.count()) + " ms; stopped";
    }

    // About 0.5 s, as the PLC link's lost-PLC rule (hardware-interface.md 3.6).
    static constexpr std::chrono::milliseconds kSilenceLimit{500};

    PlcClient& plc_;
    const SweepPlan& plan_;
    core::Progress& progress_;
    bool watching_ = false;
    std::uint16_t lastAlive_ = 0, lastEcho_ = 0;
    Clock::time_point aliveSince_{}, echoSince_{};
    PlatformSweepResult result;
};

}  // namespace

SweepPlan coveringWindow(const SweepPlan& plan, const core::PlatformWindow& window) {
    SweepPlan covering = plan;
    covering.startMdeg = static_cast<std::int32_t>(std::floor(window.startDegrees * 1000.0));
    covering.endMdeg = static_cast<std::int32_t>(std::ceil(window.endDegrees * 1000.0));
    return covering;
}

SweepPlan narrowedTo(const SweepPlan& plan, const core::PlatformWindow& window) {
    const SweepPlan covering = coveringWindow(plan, window);
    SweepPlan narrowed = plan;
    narrowed.startMdeg = std::max(plan.startMdeg, covering.startMdeg);
    narrowed.endMdeg = std::min(plan.endMdeg, covering.endMdeg);
    return narrowed.endMdeg > narrowed.startMdeg ? narrowed : plan;
}

SweepPlan followingLocatePlan(const SweepPlan& plan, const core::LocateSweepPlan& located) {
    SweepPlan following = narrowedTo(plan, located.window);
    following.speedMdps = static_cast<std::int32_t>(std::lround(located.speedDegreesPerSecond * 1000.0));
    following.accelerationMdps2 = static_cast<std::int32_t>(std::lround(located.accelerationDegreesPerSecond2 * 1000.0));
    return following;
}

std::chrono::milliseconds SweepPlan::timeout() const {
    return travelTime(std::int64_t{endMdeg} - startMdeg, speedMdps, accelerationMdps2) + timeoutMargin;
}

PlatformSweepResult runPlatformSweep(PlcClient& plc, const SweepPlan& plan, core::Progress& progress,
                                     const std::function<void()>& beforeStart,
                                     const std::function<void(const core::AngleSample&)>& onAngle) {
    SweepRun run(plc, plan, progress);
    const auto initial = plc.poll();
    if (!initial) return run.failFromClient(), run.result;
    if (!initial->readyForMotion()) {
        run.fail(PlcErrorKind::Rejected, "platform not ready for a sweep; missing: " + missingForMotion(*initial));
        return run.result;
    }

    progress.report(0.0, "Moving the platform to the start angle");
    const std::int32_t positioningSpeed = std::max(plan.speedMdps, kMinimumPositioningSpeedMdps);
    if (!plc.send(Command::MoveAbs, {plan.startMdeg, positioningSpeed, plan.accelerationMdps2}))
        return run.stopAfterFailedCommand(), run.result;
    const auto inPosition = [&](const PlcStatus& s) {
        return s.has(kInPosition) && std::abs(s.angleMdeg - plan.startMdeg) <= kPositionToleranceMdeg;
    };
    const auto positioning =
        travelTime(std::int64_t{plan.startMdeg} - initial->angleMdeg, positioningSpeed, plan.accelerationMdps2) + plan.timeoutMargin;
    if (!run.pollUntil(inPosition, positioning)) return run.result;

    // A reading at rest on the start angle, so the angle table brackets the first LiDAR lines.
    AngleRecorder recorder(onAngle);
    const auto atStart = plc.poll();
    if (!atStart) return run.failFromClient(), run.result;
    recorder.record(*atStart, run.result.angles);
    if (beforeStart) beforeStart();
    if (!plc.send(Command::StartSweep, {0, plan.speedMdps, plan.accelerationMdps2, plan.startMdeg, plan.endMdeg}))
        return run.stopAfterFailedCommand(), run.result;
    run.result.sweepId = initial->sweepId + 1;

    const double span = static_cast<double>(plan.endMdeg - plan.startMdeg);
    const auto record = [&](const PlcStatus& s) {
        recorder.record(s, run.result.angles);
        run.result.sweepId = s.sweepId;
        progress.report(span == 0.0 ? 1.0 : std::clamp((s.angleMdeg - plan.startMdeg) / span, 0.0, 1.0), "Sweeping");
    };
    const auto done = [&](const PlcStatus& s) { return s.has(kSweepDone) && !s.has(kSweepActive); };
    const auto aborted = [&](const PlcStatus& s) { return !s.has(kSweepActive) && !s.has(kSweepDone); };
    if (!run.pollUntil([&](const PlcStatus& s) { return done(s) || aborted(s); }, plan.timeout(), record)) return run.result;
    const auto last = plc.poll();
    if (!last) return run.failFromClient(), run.result;
    if (!done(*last)) return run.fail(PlcErrorKind::Aborted, abortReason(*last)), run.result;
    run.result.completed = true;
    return run.result;
}

}  // namespace wltcl::hardware
