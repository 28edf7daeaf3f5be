// wltcl-cli plc: read the platform PLC's status block, optionally send it one command; JSON out.
#include <nlohmann/json.hpp>

#include <map>
#include <optional>

#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/hardware/plc/plc_client.h"

namespace wltcl::cli {
namespace {

using hardware::plc::Command;

const std::map<QString, Command>& commandsByName() {
    static const std::map<QString, Command> kCommands = {
        {QStringLiteral("enable"), Command::Enable}, {QStringLiteral("disable"), Command::Disable},
        {QStringLiteral("home"), Command::Home},     {QStringLiteral("stop"), Command::Stop},
        {QStringLiteral("reset-fault"), Command::ResetFault}};
    return kCommands;
}

nlohmann::json statusJson(const hardware::PlcStatus& status) {
    return {{"protocol_version", status.protocolVersion},
            {"state", hardware::statusBitNames(status)},
            {"ready_for_sweep", status.readyForMotion()},
            {"fault_code", status.faultCode},
            {"angle_deg", status.angleMdeg / 1000.0},
            {"speed_deg_per_s", status.speedMdps / 1000.0},
            {"angle_time_ms", status.angleTimeMs},
            {"sweep_id", status.sweepId},
            {"limits_deg", {status.limitMinMdeg / 1000.0, status.limitMaxMdeg / 1000.0}},
            {"command_acknowledged", status.acknowledgedSequence}};
}

// Block R as the robot reads it (hardware-interface.md 3.2): the integrator checks with this what
// the robot would load by. Corners only under "ok", as every other status zeroes them.
nlohmann::json resultBlockJson(const hardware::ResultBlock& block) {
    const hardware::ResultBlockContents contents = hardware::decodeResultBlock(block);
    nlohmann::json result = {{"sequence", contents.sequence},
                             {"status", hardware::resultStatusName(contents.status)},
                             {"time_unix_s", contents.unixSeconds},
                             {"scan_id", contents.scanId}};
    if (static_cast<hardware::ResultStatus>(contents.status) == hardware::ResultStatus::Ok) result["corners_mm"] = contents.cornersMm;
    return result;
}

}  // namespace

int runPlc(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Read the platform PLC's status and the result block the robot reads; optionally send one command."));
    parser.addOption({QStringLiteral("plc"), QStringLiteral("PLC address, IPv4[:port] (default port 502)."),
                      QStringLiteral("address")});
    parser.addOption({QStringLiteral("send"), QStringLiteral("Command: enable, disable, home, stop or reset-fault."),
                      QStringLiteral("command")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Write the JSON here."), QStringLiteral("file")});
    if (!parseArguments(parser, arguments, {QStringLiteral("plc")})) return kBadInput;

    const auto settings = hardware::parsePlcAddress(parser.value(QStringLiteral("plc")).toStdString());
    if (!settings) {
        printError("--plc expects <IPv4 address>[:port], e.g. 192.168.0.10:502, not '" +
                   parser.value(QStringLiteral("plc")).toStdString() + "'");
        return kBadInput;
    }
    std::optional<Command> command;
    if (parser.isSet(QStringLiteral("send"))) {
        const auto found = commandsByName().find(parser.value(QStringLiteral("send")));
        if (found == commandsByName().end()) {
            printError("--send expects enable, disable, home, stop or reset-fault, not '" +
                       parser.value(QStringLiteral("send")).toStdString() + "'");
            return kBadInput;
        }
        command = found->second;
    }

    hardware::PlcClient client(*settings);
    if (!client.connect()) {
        printError(client.lastError().message);
        return kFailure;
    }
    if (command && !client.send(*command)) {
        printError(client.lastError().message);
        return kFailure;
    }
    const auto status = client.poll();
    if (!status) {
        printError(client.lastError().message);
        return kFailure;
    }
    const auto resultBlock = client.readResultBlock();
    if (!resultBlock) {
        printError(client.lastError().message);
        return kFailure;
    }
    nlohmann::json document = statusJson(*status);
    document["result_block"] = resultBlockJson(*resultBlock);
    try {
        writeOutput(parser.value(QStringLiteral("output")), document.dump(2));
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

}  // namespace wltcl::cli
