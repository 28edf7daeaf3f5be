#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>

#include "wltcl/hardware/modbus/register_server.h"
#include "wltcl/hardware/plc/register_map.h"
#include "wltcl/hardware/publishing/result_block.h"


namespace wltcl::hardware {

// A simulated S7-1200 with the platform servo, serving the register map over Modbus TCP on
// loopback: commands executed once per sequence number and acknowledged, a 5 ms physics tick
// with trapezoidal moves and software limits, homing, the PC heartbeat watchdog (controlled
// stop, PC_COMM_LOST latched), and faults for tests: E-stop, drive fault, dropped connections,
// delayed replies, a frozen program.
// Commands are read once per 5 ms tick, as a PLC scan cycle would.
class PlcEmulator {
public:
    struct Settings {
        std::int32_t limitMinMdeg = -5'000, limitMaxMdeg = 365'000;
        std::int32_t homeMdeg = 0;
        std::int32_t homingSpeedMdps = 90'000;
    };

    PlcEmulator();
    explicit PlcEmulator(Settings settings);
    ~PlcEmulator();
    PlcEmulator(const PlcEmulator&) = delete;
    PlcEmulator& operator=(const PlcEmulator&) = delete;

    bool start(const std::string& address = "127.0.0.1", int port = 0);
    void stop();
    int port() const { return modbus_.port(); }
    const std::string& error() const { return modbus_.error(); }

    // Fault injection.
    void setEmergencyStop(bool active);
    void setDriveFault(std::uint16_t code);
    void dropConnection() { dropRequested_ = true; }
    // A hung PLC task: Modbus still answers, but nothing in block S changes any more.
    void freezeProgram(bool frozen) { frozen_ = frozen; }
    // A misconfigured MB_SERVER: writes of the command block are answered with a Modbus exception.
    void refuseCommandWrites(bool refuse) { refuseCommands_ = refuse; }
    // A drive that cannot hold its speed (a worn belt, a badly tuned speed loop): at cruise the
    // speed swings by this fraction either way, about twice a second.
    void setSpeedRipple(double fraction) { speedRipple_ = fraction; }
    // Every reply waits this long: past the client's response timeout it looks like a dead link.
    void setReplyDelay(std::chrono::milliseconds delay) { replyDelayMs_ = static_cast<int>(delay.count()); }

    // Block R as the PLC program would read it from its DB.
    ResultBlock resultBlock() const;
    double angleDegrees() const;          // the platform's true angle, for the simulated LiDAR
    // The true angle at any moment of the last second, interpolated between physics ticks, so a
    // simulated LiDAR can give every point of a packet its own platform angle.
    double angleDegreesAt(std::chrono::steady_clock::time_point time) const;
    std::uint32_t clockMs() const;        // the PLC's millisecond clock

private:
    struct Motion {
        double angle = 0, speed = 0, target = 0, cruise = 0, accel = 0;
        bool moving = false, sweeping = false, homing = false;
    };

    void physics();
    void step(double dt);
    void readCommandBlock();
    void watchHeartbeat();
    plc::CommandResult execute(plc::Command command);
    plc::CommandResult startMove(double target, double speed, double accel);
    void haltImmediately();
    void publishStatus();
    std::uint32_t clockMsLocked() const;
    std::int32_t get32(int address) const;
    void set32(int address, std::int32_t value);

    Settings settings_;
    RegisterServer modbus_;
    mutable std::mutex mutex_;  // the platform state; taken before the register lock
    std::thread ticker_;
    std::atomic<bool> running_{false}, dropRequested_{false}, frozen_{false}, refuseCommands_{false};
    std::atomic<double> speedRipple_{0.0};
    double ripplePhase_ = 0.0;
    std::atomic<int> replyDelayMs_{0};
    Motion motion_;
    std::uint16_t faultCode_ = 0, lastSeq_ = 0, lastHeartbeat_ = 0;
    std::uint32_t sweepId_ = 0;
    bool estop_ = false, enabled_ = false, homed_ = false, commLost_ = false, sweepDone_ = false;
    bool heartbeatArmed_ = false;
    std::chrono::steady_clock::time_point started_, heartbeatSeen_;
    std::chrono::steady_clock::time_point tickTime_;  // the physics' own time: ticks are exactly 5 ms apart
    struct AngleAt {
        std::chrono::steady_clock::time_point time;
        double angle, speed;
    };
    std::deque<AngleAt> history_;  // the last second of ticks
    mutable std::condition_variable ticked_;  // a tick was added to history_
};

}  // namespace wltcl::hardware
