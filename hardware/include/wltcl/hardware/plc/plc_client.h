#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "wltcl/hardware/plc/plc_clock_mapping.h"
#include "wltcl/hardware/plc/register_map.h"
#include "wltcl/hardware/publishing/result_block.h"

typedef struct _modbus modbus_t;

namespace wltcl::hardware {

// Block S as the PC sees it (hardware-interface.md 3.2).
struct PlcStatus {
    std::uint16_t protocolVersion = 0, bits = 0, faultCode = 0, acknowledgedSequence = 0, commandResult = 0;
    std::uint16_t heartbeatEcho = 0, plcAlive = 0;
    std::int32_t angleMdeg = 0, speedMdps = 0, limitMinMdeg = 0, limitMaxMdeg = 0;
    std::uint32_t angleTimeMs = 0, sweepId = 0;
    // Filled by PlcClient::poll, not by the registers: ANGLE_TIME unwrapped to microseconds, and
    // the instant the angle was latched on the PC clock (PlcClockMapping).
    std::uint64_t angleTimeUs = 0, angleTimePcUs = 0;

    bool has(plc::StatusBit bit) const { return (bits & bit) != 0; }
    // What step 1 of the sweep sequence (3.5) requires before any motion.
    bool readyForMotion() const;
};

PlcStatus decodePlcStatus(const std::uint16_t* registers);

enum class PlcErrorKind {
    None,
    Configuration,       // our settings are wrong (address, port)
    Link,                // the connection is down: reconnect with back-off, platform state unknown
    Protocol,            // a Modbus exception: wrong register map or address, do not reconnect
    AcknowledgeTimeout,  // CMD_ACK_SEQ did not follow CMD_SEQ in time: platform state unknown
    Rejected,            // the PLC acknowledged and refused (CMD_RESULT != OK), or is not ready
    Aborted,             // the PLC ended a sweep itself: fault, E-stop, lost PC heartbeat
    SweepTimeout,        // SWEEP_DONE did not come in the time the plan allows
};

struct PlcError {
    PlcErrorKind kind = PlcErrorKind::None;
    std::string message;
};

// errno after a failed libmodbus call → which of the two classes of 4.1 it is.
PlcErrorKind classifyModbusErrno(int error);

// 65535 → 1: 0 means "no command" to the PLC.
std::uint16_t nextCommandSequence(std::uint16_t sequence);

struct PlcCommandArguments {
    std::int32_t targetMdeg = 0, speedMdps = 0, accelerationMdps2 = 0;
    std::int32_t sweepStartMdeg = 0, sweepEndMdeg = 0;
};

// The PC's Modbus TCP client of the PLC's MB_SERVER. Not thread-safe, like the libmodbus context
// it owns: one worker thread drives it. Link errors close the connection; reconnecting (with
// ReconnectBackoff) is the caller's decision.
class PlcClient {
public:
    struct Settings {
        std::string address = "127.0.0.1";
        int port = 502;
        int unitId = 1;
        std::chrono::milliseconds responseTimeout{500};
        std::chrono::milliseconds acknowledgeTimeout{1000};
        std::uint16_t watchdogMs = 1000;
        // A user that has not called the client for this long is taken as hung: the heartbeat
        // stops, so the PLC's watchdog stops the platform and latches PC_COMM_LOST, as it should.
        std::chrono::milliseconds hungAfter{20000};
    };

    explicit PlcClient(Settings settings);
    ~PlcClient();
    PlcClient(const PlcClient&) = delete;
    PlcClient& operator=(const PlcClient&) = delete;

    // The register map asks for a PC heartbeat at least every 200 ms; we send one this often,
    // on the client's own timer while connected, whatever its user is doing (assembling a
    // cloud, locating, saving, waiting for an acknowledgement).
    static constexpr std::chrono::milliseconds kHeartbeatInterval{100};

    // Connects and continues the command sequence from the PLC's CMD_ACK_SEQ (3.3).
    bool connect();
    void disconnect();
    bool connected() const;

    // One poll: heartbeat (FC06) then block S (one FC03 of 24 registers).
    std::optional<PlcStatus> poll();

    // Writes block C in one FC16 and waits for the acknowledgement.
    bool send(plc::Command command, const PlcCommandArguments& arguments = {});

    // Block R in one FC16 of 68 registers, so the PLC never sees half a result.
    bool writeResultBlock(const ResultBlock& block);
    // RESULT_SEQ as the PLC holds it, to continue the sequence after a PC restart.
    std::optional<std::uint16_t> readResultSequence();
    // Block R as the robot reads it from the PLC (one FC03 of 68 registers).
    std::optional<ResultBlock> readResultBlock();

    PlcError lastError() const;
    // Sees every status read, also those of a sweep running as a job, so displays stay live.
    void setStatusObserver(std::function<void(const PlcStatus&)> observer);
    std::uint16_t lastSequence() const;

private:
    bool fail(PlcErrorKind kind, const std::string& message);
    bool failFromErrno(const std::string& what);
    // Writes the next PC_HEARTBEAT (FC06); false with the error set when it could not.
    bool beat();
    void closeContext();
    void noteUse() { lastUse_ = std::chrono::steady_clock::now(); }
    // The heartbeat's own thread: beats whenever nothing else did for kHeartbeatInterval.
    void keepBeating();

    Settings settings_;
    // libmodbus contexts are not thread-safe: every call on the context holds this lock.
    // Recursive, because the status observer may ask the client for its error or sequence.
    mutable std::recursive_mutex mutex_;
    std::condition_variable_any wake_;
    modbus_t* context_ = nullptr;
    PlcError error_;
    std::function<void(const PlcStatus&)> observer_;
    PlcClockMapping clock_;
    std::uint16_t sequence_ = 0, heartbeat_ = 0;
    std::chrono::steady_clock::time_point lastBeat_{}, lastUse_{};
    bool stopping_ = false;
    std::thread beatThread_;
};

// "192.168.0.10" or "192.168.0.10:1502" (default port 502); nullopt when it is neither.
std::optional<PlcClient::Settings> parsePlcAddress(const std::string& text);

// The names of the set status bits ("ready", "enabled", ...), for logs and JSON.
std::vector<std::string> statusBitNames(const PlcStatus& status);

// 0.2 s doubling to a 2 s cap (hardware-interface.md 4.1).
class ReconnectBackoff {
public:
    std::chrono::milliseconds next();
    void reset() { attempts_ = 0; }

private:
    int attempts_ = 0;
};

}  // namespace wltcl::hardware
