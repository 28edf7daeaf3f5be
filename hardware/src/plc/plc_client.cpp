#include "wltcl/hardware/plc/plc_client.h"

#include <arpa/inet.h>
#include <modbus.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <thread>

#include "wltcl/hardware/common/pc_clock.h"
#include "wltcl/hardware/publishing/register_codec.h"

namespace wltcl::hardware {
namespace {

using namespace plc;

constexpr auto kAcknowledgePoll = std::chrono::milliseconds(10);

std::int32_t int32At(const std::uint16_t* registers, int address) {
    return unpackInt32({registers[address], registers[address + 1]}, WordOrder::HighWordFirst);
}

void putInt32(std::array<std::uint16_t, kCommandRegisters>& block, int address, std::int32_t value) {
    const RegisterPair pair = packInt32(value, WordOrder::HighWordFirst);
    block[static_cast<std::size_t>(address - kCommandAddress)] = pair.first;
    block[static_cast<std::size_t>(address - kCommandAddress + 1)] = pair.second;
}

const char* resultText(CommandResult result) {
    switch (result) {
    case CommandResult::Ok: return "OK";
    case CommandResult::NotReady: return "not ready";
    case CommandResult::OutOfLimits: return "out of limits";
    case CommandResult::Busy: return "busy";
    case CommandResult::Unknown: return "unknown command";
    }
    return "unexpected result code";
}

}  // namespace

bool PlcStatus::readyForMotion() const {
    return protocolVersion == kProtocolVersion && has(kReady) && has(kEnabled) && has(kHomed) && has(kRemoteEnabled) &&
           !has(kFault) && !has(kPcCommLost);
}

PlcStatus decodePlcStatus(const std::uint16_t* registers) {
    PlcStatus status;
    status.protocolVersion = registers[kProtoVer];
    status.bits = registers[kStatus];
    status.faultCode = registers[kFaultCode];
    status.acknowledgedSequence = registers[kCmdAckSeq];
    status.commandResult = registers[kCmdResult];
    status.heartbeatEcho = registers[kHbEcho];
    status.plcAlive = registers[kPlcAlive];
    status.angleMdeg = int32At(registers, kActAngle);
    status.speedMdps = int32At(registers, kActSpeed);
    status.angleTimeMs = static_cast<std::uint32_t>(int32At(registers, kAngleTime));
    status.sweepId = static_cast<std::uint32_t>(int32At(registers, kSweepId));
    status.limitMinMdeg = int32At(registers, kLimitMin);
    status.limitMaxMdeg = int32At(registers, kLimitMax);
    return status;
}

PlcErrorKind classifyModbusErrno(int error) {
    // Modbus exceptions and oversized requests are answers from a working link: a mapping fault.
    if ((error >= EMBXILFUN && error <= EMBXGTAR) || error == EMBMDATA) return PlcErrorKind::Protocol;
    return PlcErrorKind::Link;
}

std::uint16_t nextCommandSequence(std::uint16_t sequence) {
    return sequence == 0xFFFF ? std::uint16_t{1} : static_cast<std::uint16_t>(sequence + 1);
}

PlcClient::PlcClient(Settings settings)
    : settings_(std::move(settings)), beatThread_([this] { keepBeating(); }) {}

PlcClient::~PlcClient() {
    {
        std::lock_guard<std::recursive_mutex> lock(mutex_);
        stopping_ = true;
    }
    wake_.notify_all();
    beatThread_.join();
    closeContext();
}

void PlcClient::keepBeating() {
    std::unique_lock<std::recursive_mutex> lock(mutex_);
    while (!stopping_) {
        wake_.wait_for(lock, kHeartbeatInterval / 2);
        if (stopping_ || !context_) continue;
        const auto now = std::chrono::steady_clock::now();
        if (now - lastBeat_ < kHeartbeatInterval || now - lastUse_ > settings_.hungAfter) continue;
        beat();  // a link error closes the context; the user's next call reports it
    }
}

bool PlcClient::connected() const {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    return context_ != nullptr;
}

PlcError PlcClient::lastError() const {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    return error_;
}

void PlcClient::setStatusObserver(std::function<void(const PlcStatus&)> observer) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    observer_ = std::move(observer);
}

std::uint16_t PlcClient::lastSequence() const {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    return sequence_;
}

bool PlcClient::connect() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    noteUse();
    closeContext();
    in_addr parsed{};
    // libmodbus 3.1.6 accepts any string here and fails late and obscurely.
    if (inet_pton(AF_INET, settings_.address.c_str(), &parsed) != 1)
        return fail(PlcErrorKind::Configuration, "PLC address '" + settings_.address + "' is not an IPv4 address (e.g. 192.168.0.10)");
    if (settings_.port < 1 || settings_.port > 65535)
        return fail(PlcErrorKind::Configuration, "PLC port " + std::to_string(settings_.port) + " is outside 1..65535");
    context_ = modbus_new_tcp(settings_.address.c_str(), settings_.port);
    if (!context_) return fail(PlcErrorKind::Configuration, "cannot create a Modbus context");
    modbus_set_slave(context_, settings_.unitId);
    const auto timeout = settings_.responseTimeout.count();
    modbus_set_response_timeout(context_, static_cast<std::uint32_t>(timeout / 1000),
                                static_cast<std::uint32_t>((timeout % 1000) * 1000));
    if (modbus_connect(context_) != 0) return failFromErrno("connect");
    std::uint16_t acknowledged = 0;
    if (modbus_read_registers(context_, kCmdAckSeq, 1, &acknowledged) != 1) return failFromErrno("read CMD_ACK_SEQ");
    sequence_ = acknowledged;  // the next command is CMD_ACK_SEQ + 1, never a replay
    clock_.reset();
    error_ = {};
    return true;
}

void PlcClient::disconnect() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    closeContext();
}

void PlcClient::closeContext() {
    if (!context_) return;
    modbus_close(context_);
    modbus_free(context_);
    context_ = nullptr;
}

std::optional<PlcStatus> PlcClient::poll() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    noteUse();
    if (!context_) {
        fail(PlcErrorKind::Link, "not connected to the PLC");
        return std::nullopt;
    }
    if (!beat()) return std::nullopt;
    std::array<std::uint16_t, kStatusRegisters> registers{};
    if (modbus_read_registers(context_, kStatusAddress, kStatusRegisters, registers.data()) != kStatusRegisters) {
        failFromErrno("read the status block");
        return std::nullopt;
    }
    const std::uint64_t receivedUs = pcClockMicroseconds();
    PlcStatus status = decodePlcStatus(registers.data());
    if (status.protocolVersion != kProtocolVersion) {
        fail(PlcErrorKind::Protocol, "PLC speaks register map version " + std::to_string(status.protocolVersion >> 8) + "." +
                                         std::to_string(status.protocolVersion & 0xFF) + ", expected 1.0");
        return std::nullopt;
    }
    const PlcClockMapping::Reading latched = clock_.observe(status.angleTimeMs, receivedUs);
    status.angleTimeUs = latched.plcUs;
    status.angleTimePcUs = latched.pcUs;
    if (observer_) observer_(status);
    return status;
}

bool PlcClient::beat() {
    heartbeat_ = static_cast<std::uint16_t>(heartbeat_ + 1);
    if (modbus_write_register(context_, kPcHeartbeat, heartbeat_) != 1) return failFromErrno("write PC_HEARTBEAT");
    lastBeat_ = std::chrono::steady_clock::now();
    return true;
}

bool PlcClient::send(Command command, const PlcCommandArguments& arguments) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    noteUse();
    if (!context_) return fail(PlcErrorKind::Link, "not connected to the PLC");
    const std::uint16_t sequence = nextCommandSequence(sequence_);
    heartbeat_ = static_cast<std::uint16_t>(heartbeat_ + 1);
    std::array<std::uint16_t, kCommandRegisters> block{};
    block[kCmdCode - kCommandAddress] = static_cast<std::uint16_t>(command);
    block[kCmdSeq - kCommandAddress] = sequence;
    block[kPcHeartbeat - kCommandAddress] = heartbeat_;
    block[kWatchdogMs - kCommandAddress] = settings_.watchdogMs;
    putInt32(block, kTarget, arguments.targetMdeg);
    putInt32(block, kSpeed, arguments.speedMdps);
    putInt32(block, kAccel, arguments.accelerationMdps2);
    putInt32(block, kSweepStart, arguments.sweepStartMdeg);
    putInt32(block, kSweepEnd, arguments.sweepEndMdeg);
    if (modbus_write_registers(context_, kCommandAddress, kCommandRegisters, block.data()) != kCommandRegisters)
        return failFromErrno("write the command block");
    sequence_ = sequence;
    lastBeat_ = std::chrono::steady_clock::now();

    const auto deadline = std::chrono::steady_clock::now() + settings_.acknowledgeTimeout;
    std::array<std::uint16_t, 2> reply{};  // CMD_ACK_SEQ, CMD_RESULT
    // The wait holds the lock, so the heartbeat's thread cannot beat meanwhile: beat here.
    while (std::chrono::steady_clock::now() < deadline) {
        if (std::chrono::steady_clock::now() - lastBeat_ >= kHeartbeatInterval && !beat()) return false;
        if (modbus_read_registers(context_, kCmdAckSeq, 2, reply.data()) != 2) return failFromErrno("read CMD_ACK_SEQ");
        if (reply[0] == sequence) {
            const auto result = static_cast<CommandResult>(reply[1]);
            if (result == CommandResult::Ok) {
                error_ = {};
                return true;
            }
            return fail(PlcErrorKind::Rejected, std::string("PLC refused command ") + std::to_string(static_cast<int>(command)) +
                                                    ": " + resultText(result));
        }
        std::this_thread::sleep_for(kAcknowledgePoll);
    }
    return fail(PlcErrorKind::AcknowledgeTimeout, "PLC did not acknowledge command sequence " + std::to_string(sequence) +
                                                      " within " + std::to_string(settings_.acknowledgeTimeout.count()) +
                                                      " ms; platform state unknown");
}

bool PlcClient::writeResultBlock(const ResultBlock& block) {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    noteUse();
    if (!context_) return fail(PlcErrorKind::Link, "not connected to the PLC");
    if (modbus_write_registers(context_, kResultBlockAddress, kResultBlockRegisters, block.data()) != kResultBlockRegisters)
        return failFromErrno("write the result block");
    return true;
}

std::optional<std::uint16_t> PlcClient::readResultSequence() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    noteUse();
    if (!context_) {
        fail(PlcErrorKind::Link, "not connected to the PLC");
        return std::nullopt;
    }
    std::uint16_t sequence = 0;
    if (modbus_read_registers(context_, kResultBlockAddress, 1, &sequence) != 1) {
        failFromErrno("read RESULT_SEQ");
        return std::nullopt;
    }
    return sequence;
}

std::optional<ResultBlock> PlcClient::readResultBlock() {
    std::lock_guard<std::recursive_mutex> lock(mutex_);
    noteUse();
    if (!context_) {
        fail(PlcErrorKind::Link, "not connected to the PLC");
        return std::nullopt;
    }
    ResultBlock block{};
    if (modbus_read_registers(context_, kResultBlockAddress, kResultBlockRegisters, block.data()) != kResultBlockRegisters) {
        failFromErrno("read the result block");
        return std::nullopt;
    }
    return block;
}

bool PlcClient::fail(PlcErrorKind kind, const std::string& message) {
    error_ = {kind, message};
    return false;
}

bool PlcClient::failFromErrno(const std::string& what) {
    const int error = errno;
    const PlcErrorKind kind = classifyModbusErrno(error);
    const std::string message = "PLC " + settings_.address + ":" + std::to_string(settings_.port) + ": " + what +
                                " failed: " + modbus_strerror(error);
    // Closing on a link error also drops late frames after a timeout, so none is read as a reply.
    if (kind == PlcErrorKind::Link) closeContext();
    return fail(kind, message);
}

std::optional<PlcClient::Settings> parsePlcAddress(const std::string& text) {
    PlcClient::Settings settings;
    const auto colon = text.find(':');
    settings.address = text.substr(0, colon);
    in_addr parsed{};
    if (inet_pton(AF_INET, settings.address.c_str(), &parsed) != 1) return std::nullopt;
    if (colon == std::string::npos) return settings;
    const std::string port = text.substr(colon + 1);
    if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
    settings.port = std::stoi(port);
    if (settings.port < 1 || settings.port > 65535) return std::nullopt;
    return settings;
}

std::vector<std::string> statusBitNames(const PlcStatus& status) {
    static const std::pair<StatusBit, const char*> kNames[] = {
        {kReady, "ready"}, {kEnabled, "enabled"}, {kHomed, "homed"}, {kMoving, "moving"}, {kInPosition, "in_position"},
        {kSweepActive, "sweep_active"}, {kSweepDone, "sweep_done"}, {kFault, "fault"}, {kEstopActive, "estop_active"},
        {kLimitPos, "limit_positive"}, {kLimitNeg, "limit_negative"}, {kPcCommLost, "pc_comm_lost"},
        {kRemoteEnabled, "remote_enabled"}};
    std::vector<std::string> names;
    for (const auto& [bit, name] : kNames)
        if (status.has(bit)) names.emplace_back(name);
    return names;
}

std::chrono::milliseconds ReconnectBackoff::next() {
    const int exponent = std::min(attempts_, 4);
    ++attempts_;
    return std::min(std::chrono::milliseconds(200 << exponent), std::chrono::milliseconds(2000));
}

}  // namespace wltcl::hardware
