#include "wltcl/hardware/plc/plc_emulator.h"

#include <algorithm>
#include <cmath>

#include "wltcl/hardware/publishing/register_codec.h"

namespace wltcl::hardware {
namespace {

using namespace plc;

constexpr auto kTick = std::chrono::milliseconds(5);
constexpr std::size_t kHistoryTicks = 200;
constexpr auto kLongestExtrapolation = std::chrono::milliseconds(50);
constexpr double kDefaultAccelerationDps2 = 90.0;
constexpr double kInPositionToleranceDegrees = 0.01;
constexpr std::uint16_t kEstopFaultCode = 1;

double degrees(std::int32_t milliDegrees) { return milliDegrees / 1000.0; }
std::int32_t milliDegrees(double degrees) { return static_cast<std::int32_t>(std::lround(degrees * 1000.0)); }

bool isMotion(Command command) {
    return command == Command::Home || command == Command::MoveAbs || command == Command::StartSweep;
}

}  // namespace

PlcEmulator::PlcEmulator() : PlcEmulator(Settings{}) {}

PlcEmulator::PlcEmulator(Settings settings) : settings_(settings) {
    motion_.angle = degrees(settings_.homeMdeg) + 12.345;  // unhomed: somewhere near home
}

PlcEmulator::~PlcEmulator() { stop(); }

bool PlcEmulator::start(const std::string& address, int port) {
    stop();
    if (!modbus_.open(address, port)) return false;
    started_ = heartbeatSeen_ = tickTime_ = std::chrono::steady_clock::now();
    history_.clear();
    publishStatus();
    RegisterServer::Hooks hooks;
    hooks.beforeReply = [this] {
        if (const int delay = replyDelayMs_; delay > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay));
    };
    hooks.dropConnection = [this] { return dropRequested_.exchange(false); };
    hooks.refuseWrite = [this](int address, int count) {
        return refuseCommands_ && address < kCommandAddress + kCommandRegisters && address + count > kCommandAddress;
    };
    modbus_.start(std::move(hooks));
    running_ = true;
    ticker_ = std::thread([this] { physics(); });
    return true;
}

void PlcEmulator::stop() {
    running_ = false;
    if (ticker_.joinable()) ticker_.join();
    modbus_.close();
}

void PlcEmulator::physics() {
    auto next = tickTime_;
    while (running_) {
        next += kTick;
        std::this_thread::sleep_until(next);
        if (frozen_) continue;
        std::lock_guard<std::mutex> lock(mutex_);
        const auto registersLock = modbus_.lock();
        tickTime_ = next;
        readCommandBlock();
        watchHeartbeat();
        step(std::chrono::duration<double>(kTick).count());
        history_.push_back({tickTime_, motion_.angle, motion_.speed});
        if (history_.size() > kHistoryTicks) history_.pop_front();
        publishStatus();
        ticked_.notify_all();
    }
}

void PlcEmulator::readCommandBlock() {
    const std::uint16_t* registers = modbus_.registers();
    const std::uint16_t heartbeat = registers[kPcHeartbeat];
    if (heartbeat != lastHeartbeat_) {
        lastHeartbeat_ = heartbeat;
        heartbeatSeen_ = std::chrono::steady_clock::now();
        heartbeatArmed_ = true;
    }
    const std::uint16_t sequence = registers[kCmdSeq];
    if (sequence == 0 || sequence == lastSeq_) return;  // edge-triggered: once per new CMD_SEQ
    lastSeq_ = sequence;
    const std::uint16_t code = registers[kCmdCode];
    const CommandResult result =
        code > static_cast<std::uint16_t>(Command::ResetFault) ? CommandResult::Unknown : execute(static_cast<Command>(code));
    modbus_.registers()[kCmdAckSeq] = sequence;
    modbus_.registers()[kCmdResult] = static_cast<std::uint16_t>(result);
}

void PlcEmulator::watchHeartbeat() {
    if (!heartbeatArmed_ || commLost_) return;
    const int requested = modbus_.registers()[kWatchdogMs];
    const int timeoutMs = requested == 0 ? 1000 : std::clamp(requested, 200, 2000);
    if (std::chrono::steady_clock::now() - heartbeatSeen_ < std::chrono::milliseconds(timeoutMs)) return;
    commLost_ = true;
    execute(Command::Stop);
}

CommandResult PlcEmulator::execute(Command command) {
    const bool faulted = estop_ || faultCode_ != 0;
    if (isMotion(command) && (faulted || !enabled_ || commLost_)) return CommandResult::NotReady;
    if (isMotion(command) && motion_.moving) return CommandResult::Busy;
    switch (command) {
    case Command::Nop: return CommandResult::Ok;
    case Command::Enable:
        if (faulted) return CommandResult::NotReady;
        enabled_ = true;
        return CommandResult::Ok;
    case Command::Disable:
        haltImmediately();
        enabled_ = false;
        return CommandResult::Ok;
    case Command::Home: {
        motion_.homing = true;
        const double speed = degrees(settings_.homingSpeedMdps);
        return startMove(degrees(settings_.homeMdeg), speed, kDefaultAccelerationDps2);
    }
    case Command::MoveAbs: {
        if (!homed_) return CommandResult::NotReady;
        return startMove(degrees(get32(kTarget)), degrees(get32(kSpeed)), degrees(get32(kAccel)));
    }
    case Command::StartSweep: {
        if (!homed_) return CommandResult::NotReady;
        const double start = degrees(get32(kSweepStart)), end = degrees(get32(kSweepEnd));
        if (start < degrees(settings_.limitMinMdeg) || start > degrees(settings_.limitMaxMdeg)) return CommandResult::OutOfLimits;
        if (std::abs(motion_.angle - start) > kInPositionToleranceDegrees) return CommandResult::NotReady;
        const CommandResult result = startMove(end, degrees(get32(kSpeed)), degrees(get32(kAccel)));
        if (result != CommandResult::Ok) return result;
        motion_.sweeping = true;
        sweepDone_ = false;
        ++sweepId_;
        return result;
    }
    case Command::Stop:
        if (motion_.moving) {  // a controlled ramp: the target becomes the stopping point
            const double stopping = motion_.speed * std::abs(motion_.speed) / (2.0 * motion_.accel);
            motion_.target = motion_.angle + stopping;
            motion_.cruise = 0.0;
        }
        motion_.sweeping = motion_.homing = false;
        return CommandResult::Ok;
    case Command::ResetFault:
        if (estop_) return CommandResult::NotReady;
        faultCode_ = 0;
        commLost_ = false;
        heartbeatSeen_ = std::chrono::steady_clock::now();
        return CommandResult::Ok;
    }
    return CommandResult::Unknown;
}

CommandResult PlcEmulator::startMove(double target, double speed, double accel) {
    if (target < degrees(settings_.limitMinMdeg) || target > degrees(settings_.limitMaxMdeg)) {
        motion_.homing = false;
        return CommandResult::OutOfLimits;
    }
    if (speed <= 0.0) {
        motion_.homing = false;
        return CommandResult::NotReady;
    }
    motion_.target = target;
    motion_.cruise = speed;
    motion_.accel = accel > 0.0 ? accel : kDefaultAccelerationDps2;
    motion_.moving = true;
    return CommandResult::Ok;
}

// Trapezoidal profile: the speed never exceeds what still lets the platform stop at the target.
void PlcEmulator::step(double dt) {
    if (!motion_.moving) return;
    const double remaining = motion_.target - motion_.angle;
    const double direction = remaining >= 0.0 ? 1.0 : -1.0;
    const double brakeLimited = std::sqrt(2.0 * motion_.accel * std::abs(remaining));
    constexpr double kRippleHz = 2.0;
    ripplePhase_ = std::fmod(ripplePhase_ + 2.0 * M_PI * kRippleHz * dt, 2.0 * M_PI);
    const double cruise = std::max(motion_.cruise, 0.0) * (1.0 + speedRipple_.load() * std::sin(ripplePhase_));
    const double desired = direction * std::min(cruise, brakeLimited);
    const double change = std::clamp(desired - motion_.speed, -motion_.accel * dt, motion_.accel * dt);
    motion_.speed += change;
    const double advance = motion_.speed * dt;
    const bool arrives = std::abs(advance) >= std::abs(remaining) || std::abs(remaining) < 1e-6 ||
                         (motion_.cruise == 0.0 && std::abs(motion_.speed) < motion_.accel * dt);
    if (!arrives) {
        motion_.angle += advance;
        return;
    }
    if (motion_.cruise > 0.0)
        motion_.angle = motion_.target;
    else
        motion_.target = motion_.angle;  // a stop ramp ends wherever it ends, and is in position there
    motion_.speed = 0.0;
    motion_.moving = false;
    if (motion_.homing) homed_ = true;
    if (motion_.sweeping) sweepDone_ = true;
    motion_.homing = motion_.sweeping = false;
}

void PlcEmulator::haltImmediately() {
    motion_.speed = 0.0;
    motion_.moving = motion_.sweeping = motion_.homing = false;
}

void PlcEmulator::publishStatus() {
    std::uint16_t* registers = modbus_.registers();
    const bool faulted = estop_ || faultCode_ != 0;
    std::uint16_t bits = kRemoteEnabled;
    if (!faulted) bits |= kReady;
    if (enabled_) bits |= kEnabled;
    if (homed_) bits |= kHomed;
    if (motion_.moving) bits |= kMoving;
    if (enabled_ && !motion_.moving && std::abs(motion_.angle - motion_.target) <= kInPositionToleranceDegrees)
        bits |= kInPosition;
    if (motion_.sweeping) bits |= kSweepActive;
    if (sweepDone_) bits |= kSweepDone;
    if (faulted) bits |= kFault;
    if (estop_) bits |= kEstopActive;
    if (motion_.angle >= degrees(settings_.limitMaxMdeg)) bits |= kLimitPos;
    if (motion_.angle <= degrees(settings_.limitMinMdeg)) bits |= kLimitNeg;
    if (commLost_) bits |= kPcCommLost;
    // The angle belongs to the tick, so its time stamp is the tick's, not the moment of writing.
    const auto now = static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(tickTime_ - started_).count());
    registers[kProtoVer] = kProtocolVersion;
    registers[kStatus] = bits;
    registers[kFaultCode] = faultCode_;
    registers[kHbEcho] = lastHeartbeat_;
    registers[kPlcAlive] = static_cast<std::uint16_t>(now / 10);
    set32(kActAngle, milliDegrees(motion_.angle));
    set32(kActSpeed, milliDegrees(motion_.speed));
    set32(kAngleTime, static_cast<std::int32_t>(now));
    set32(kSweepId, static_cast<std::int32_t>(sweepId_));
    set32(kLimitMin, settings_.limitMinMdeg);
    set32(kLimitMax, settings_.limitMaxMdeg);
}

void PlcEmulator::setEmergencyStop(bool active) {
    std::lock_guard<std::mutex> lock(mutex_);
    estop_ = active;
    if (!active) return;
    haltImmediately();  // the safety circuit cuts the drive: no ramp
    enabled_ = false;
    if (faultCode_ == 0) faultCode_ = kEstopFaultCode;
}

void PlcEmulator::setDriveFault(std::uint16_t code) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (code == 0) return;  // faults are latched; only RESET_FAULT clears them
    faultCode_ = code;
    haltImmediately();
    enabled_ = false;
}

ResultBlock PlcEmulator::resultBlock() const {
    const auto lock = modbus_.lock();
    ResultBlock block{};
    std::copy_n(modbus_.registers() + kResultBlockAddress, block.size(), block.begin());
    return block;
}

double PlcEmulator::angleDegrees() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return motion_.angle;
}

double PlcEmulator::angleDegreesAt(std::chrono::steady_clock::time_point time) const {
    std::unique_lock<std::mutex> lock(mutex_);
    // On a loaded machine the physics thread can run late. The scanner must then see the angle the
    // platform will have had, not a guess from the last speed (wrong on a ramp), or the simulated
    // device measures a bay the PLC's own angle reports do not describe.
    ticked_.wait_until(lock, time + kLongestExtrapolation, [&] {
        return !running_ || frozen_ || history_.empty() || history_.back().time >= time;
    });
    if (history_.empty()) return motion_.angle;
    const auto seconds = [](auto duration) { return std::chrono::duration<double>(duration).count(); };
    if (time >= history_.back().time) {
        const auto ahead = std::min<std::chrono::steady_clock::duration>(time - history_.back().time, kLongestExtrapolation);
        return history_.back().angle + history_.back().speed * seconds(ahead);
    }
    if (time <= history_.front().time) return history_.front().angle;
    const auto after = std::lower_bound(history_.begin(), history_.end(), time,
                                        [](const AngleAt& sample, auto t) { return sample.time < t; });
    const auto before = std::prev(after);
    const double fraction = seconds(time - before->time) / seconds(after->time - before->time);
    return before->angle + fraction * (after->angle - before->angle);
}

std::uint32_t PlcEmulator::clockMs() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return clockMsLocked();
}

std::uint32_t PlcEmulator::clockMsLocked() const {
    return static_cast<std::uint32_t>(
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - started_).count());
}

std::int32_t PlcEmulator::get32(int address) const {
    return unpackInt32({modbus_.registers()[address], modbus_.registers()[address + 1]}, WordOrder::HighWordFirst);
}

void PlcEmulator::set32(int address, std::int32_t value) {
    const RegisterPair pair = packInt32(value, WordOrder::HighWordFirst);
    modbus_.registers()[address] = pair.first;
    modbus_.registers()[address + 1] = pair.second;
}

}  // namespace wltcl::hardware
