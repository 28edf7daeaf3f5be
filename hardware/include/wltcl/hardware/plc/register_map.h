#pragma once

#include <cstdint>

namespace wltcl::hardware::plc {

// The PC<->PLC register map, protocol 0x0100 (hardware-interface.md 3.2); 0-based libmodbus
// addresses, 32-bit values high word first.
constexpr std::uint16_t kProtocolVersion = 0x0100;
constexpr int kRegisterCount = 200;

// Block S: status, written by the PLC.
constexpr int kStatusAddress = 0;
constexpr int kStatusRegisters = 24;
enum StatusRegister : int {
    kProtoVer = 0, kStatus = 1, kFaultCode = 2, kCmdAckSeq = 3, kCmdResult = 4, kHbEcho = 5, kPlcAlive = 6,
    kActAngle = 8, kActSpeed = 10, kAngleTime = 12, kSweepId = 14, kLimitMin = 16, kLimitMax = 18,
};
enum StatusBit : std::uint16_t {
    kReady = 1 << 0, kEnabled = 1 << 1, kHomed = 1 << 2, kMoving = 1 << 3, kInPosition = 1 << 4,
    kSweepActive = 1 << 5, kSweepDone = 1 << 6, kFault = 1 << 7, kEstopActive = 1 << 8, kLimitPos = 1 << 9,
    kLimitNeg = 1 << 10, kPcCommLost = 1 << 11, kRemoteEnabled = 1 << 12,
};

// Block C: command, written by the PC in one request.
constexpr int kCommandAddress = 32;
constexpr int kCommandRegisters = 16;
enum CommandRegister : int {
    kCmdCode = 32, kCmdSeq = 33, kPcHeartbeat = 34, kWatchdogMs = 35, kTarget = 36, kSpeed = 38, kAccel = 40,
    kSweepStart = 42, kSweepEnd = 44,
};
enum class Command : std::uint16_t { Nop = 0, Enable = 1, Disable = 2, Home = 3, MoveAbs = 4, StartSweep = 5, Stop = 6, ResetFault = 7 };
enum class CommandResult : std::uint16_t { Ok = 0, NotReady = 1, OutOfLimits = 2, Busy = 3, Unknown = 4 };

}  // namespace wltcl::hardware::plc
