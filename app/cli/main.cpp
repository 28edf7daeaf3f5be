// wltcl-cli: every job of the product without a GUI, JSON in and out.
#include <QCoreApplication>
#include <QStringList>

#include <cstring>
#include <iostream>
#include <vector>

#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/hardware/publishing/register_codec.h"

namespace {

const std::vector<wltcl::cli::CliCommand>& commands() {
    static const std::vector<wltcl::cli::CliCommand> all{
        {"info", "describe a PCD/PLY cloud as JSON", wltcl::cli::runInfo},
        {"locate", "find the 8 compartment key points in a vehicle cloud", wltcl::cli::runLocate},
        {"dataset", "generate a synthetic truck dataset (PCD + truth JSON)", wltcl::cli::runDataset},
        {"eval", "evaluate the locator on a dataset (ADD tables)", wltcl::cli::runEval},
        {"eval-site", "commission simulated sites and score the board fits (issue 13)", wltcl::cli::runSiteEval},
        {"site", "build the site file from a scene and the 4 reflector boxes", wltcl::cli::runSite},
        {"calibrate", "calibrate the LiDAR mounting from raw sweeps of boards", wltcl::cli::runCalibrate},
        {"assemble", "assemble a raw sweep into a PCD cloud with a calibration", wltcl::cli::runAssemble},
        {"simulate-calibration", "write a simulated calibration sweep", wltcl::cli::runSimulateCalibration},
        {"plc", "read the platform PLC's status, optionally send it one command", wltcl::cli::runPlc},
        {"lidar", "read or change the LiDAR's configuration over its HTTP API", wltcl::cli::runLidar},
        {"scan", "sweep the platform, assemble the cloud; with a site, locate and publish", wltcl::cli::runScan},
    };
    return all;
}

void printUsage(std::ostream& out) {
    out << "usage: wltcl-cli <command> [options]   (wltcl-cli <command> --help for details)\n\n"
           "commands:\n";
    for (const auto& command : commands())
        out << "  " << command.name << std::string(22 - std::strlen(command.name), ' ')
            << command.summary << '\n';
    out << "\nexit codes: 0 success, 1 device failure or aborted scan, 2 bad input or arguments, 3 no compartment found\n";
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication application(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("wltcl-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(WLTCL_VERSION));
    const QStringList arguments = QCoreApplication::arguments();
    if (arguments.size() < 2) {
        printUsage(std::cerr);
        return wltcl::cli::kBadInput;
    }
    const QString name = arguments.at(1);
    if (name == QLatin1String("--version") || name == QLatin1String("version")) {
        std::cout << "wltcl-cli " << WLTCL_VERSION << " (libmodbus "
                  << wltcl::hardware::modbusLibraryVersion() << ")\n";
        return wltcl::cli::kSuccess;
    }
    if (name == QLatin1String("--help") || name == QLatin1String("-h")) {
        printUsage(std::cout);
        return wltcl::cli::kSuccess;
    }
    for (const auto& command : commands()) {
        if (name == QLatin1String(command.name)) {
            QStringList rest = arguments.mid(1);
            rest[0] = QStringLiteral("wltcl-cli ") + name;
            // Every command catches the errors it expects; this catches the rest, so that no
            // input ends the program with an abort and a core dump.
            try {
                return command.run(rest);
            } catch (const wltcl::core::InputError& error) {
                wltcl::cli::printError(error.what());
                return wltcl::cli::kBadInput;
            } catch (const std::exception& error) {
                wltcl::cli::printError(std::string("unexpected error: ") + error.what());
                return wltcl::cli::kFailure;
            }
        }
    }
    wltcl::cli::printError("unknown command '" + name.toStdString() + "' (see wltcl-cli --help)");
    return wltcl::cli::kBadInput;
}
