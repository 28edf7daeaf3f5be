// wltcl-sim: the simulated loading bay as separate devices on the network, for trying the
// product and for integration tests across processes: a PLC on Modbus TCP and a Lakibeam 1 that
// sends MSOP packets over UDP, ray-cast from the bay at the platform angle the PLC reports.
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <iostream>

#include <nlohmann/json.hpp>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/hardware/common/termination_signals.h"
#include "wltcl/hardware/simulation/mesh_truck_options.h"
#include "wltcl/hardware/simulation/simulated_devices.h"

namespace {

struct Options {
    wltcl::hardware::SimulatedDevices::Settings devices;
    QString siteOut;
    double durationSeconds = 0.0;  // 0: until SIGINT or SIGTERM
};

QHostAddress parseDestination(const QString& text, quint16& port) {
    const int colon = text.lastIndexOf(QLatin1Char(':'));
    bool ok = colon > 0;
    const uint value = ok ? text.mid(colon + 1).toUInt(&ok) : 0;
    const QHostAddress address(colon > 0 ? text.left(colon) : text);
    if (!ok || value == 0 || value > 65535 || address.isNull())
        throw wltcl::core::InputError("--lidar-destination expects <IPv4>:<port>, e.g. 127.0.0.1:2368, not '" +
                                      text.toStdString() + "'");
    port = static_cast<quint16>(value);
    return address;
}

Options parseOptions(const QCoreApplication& application) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Simulated loading bay: a PLC (Modbus TCP) and a Lakibeam 1 LiDAR (MSOP over UDP, configuration over HTTP) on the real protocols."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({QStringLiteral("plc-address"), QStringLiteral("Address the PLC listens on (default 127.0.0.1)."),
                      QStringLiteral("ip"), QStringLiteral("127.0.0.1")});
    parser.addOption({QStringLiteral("plc-port"), QStringLiteral("Modbus TCP port (default 5020; 0 picks a free one)."),
                      QStringLiteral("port"), QStringLiteral("5020")});
    parser.addOption({QStringLiteral("lidar-destination"), QStringLiteral("Where the LiDAR sends (default 127.0.0.1:2368)."),
                      QStringLiteral("ip:port"), QStringLiteral("127.0.0.1:2368")});
    parser.addOption({QStringLiteral("lidar-http-port"),
                      QStringLiteral("Port of the LiDAR's configuration web server (default 8080; 0 picks a free one)."),
                      QStringLiteral("port"), QStringLiteral("8080")});
    parser.addOption({QStringLiteral("laser-off"), QStringLiteral("The LiDAR arrives with its laser off (enable it over HTTP).")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Which truck is parked (default 1)."), QStringLiteral("n"),
                      QStringLiteral("1")});
    parser.addOption({QStringLiteral("truck"), QStringLiteral("small, medium, large or none (default medium)."),
                      QStringLiteral("size"), QStringLiteral("medium")});
    wltcl::hardware::addMeshTruckOptions(parser);
    parser.addOption({QStringLiteral("site-out"), QStringLiteral("Commission the bay and write its site file here."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("duration"), QStringLiteral("Stop after this many seconds (default: run until stopped)."),
                      QStringLiteral("s")});
    parser.process(application);

    Options options;
    options.devices.plcAddress = parser.value(QStringLiteral("plc-address")).toStdString();
    bool ok = false;
    options.devices.plcPort = parser.value(QStringLiteral("plc-port")).toInt(&ok);
    if (!ok || options.devices.plcPort < 0 || options.devices.plcPort > 65535)
        throw wltcl::core::InputError("--plc-port expects 0..65535");
    options.devices.lidarDestination = parseDestination(parser.value(QStringLiteral("lidar-destination")), options.devices.lidarPort);
    const uint httpPort = parser.value(QStringLiteral("lidar-http-port")).toUInt(&ok);
    if (!ok || httpPort > 65535) throw wltcl::core::InputError("--lidar-http-port expects 0..65535");
    options.devices.lidarHttpPort = static_cast<quint16>(httpPort);
    options.devices.laserEnabled = !parser.isSet(QStringLiteral("laser-off"));
    options.devices.seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok) throw wltcl::core::InputError("--seed expects a whole number");
    const QString truck = parser.value(QStringLiteral("truck"));
    if (truck == QLatin1String("none")) options.devices.truck.reset();
    else if (truck == QLatin1String("small")) options.devices.truck = wltcl::core::SizeClass::Small;
    else if (truck == QLatin1String("medium")) options.devices.truck = wltcl::core::SizeClass::Medium;
    else if (truck == QLatin1String("large")) options.devices.truck = wltcl::core::SizeClass::Large;
    else throw wltcl::core::InputError("--truck expects small, medium, large or none, not '" + truck.toStdString() + "'");
    options.devices.meshTruck = wltcl::hardware::meshTruckFrom(parser);
    options.siteOut = parser.value(QStringLiteral("site-out"));
    if (parser.isSet(QStringLiteral("duration"))) {
        options.durationSeconds = parser.value(QStringLiteral("duration")).toDouble(&ok);
        if (!ok || options.durationSeconds <= 0) throw wltcl::core::InputError("--duration expects seconds above 0");
    }
    return options;
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication application(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("wltcl-sim"));
    QCoreApplication::setApplicationVersion(QStringLiteral(WLTCL_VERSION));
    Options options;
    try {
        options = parseOptions(application);
    } catch (const wltcl::core::InputError& error) {
        std::cerr << "wltcl-sim: " << error.what() << '\n';
        return 2;
    }
    wltcl::hardware::SimulatedDevices devices;
    if (!devices.start(options.devices)) {
        std::cerr << "wltcl-sim: " << devices.error() << '\n';
        return 1;
    }
    nlohmann::json ready{{"plc", options.devices.plcAddress + ":" + std::to_string(devices.plcPort())},
                         {"lidar_destination", options.devices.lidarDestination.toString().toStdString() + ":" +
                                                   std::to_string(options.devices.lidarPort)},
                         {"lidar_http", "127.0.0.1:" + std::to_string(devices.lidarHttpPort())},
                         {"seed", options.devices.seed},
                         {"truck", devices.bay().hasTruck}};
    if (!options.siteOut.isEmpty()) {
        try {
            wltcl::core::saveSite(wltcl::core::commissionSite(devices.bay(), options.devices.seed), options.siteOut.toStdString());
            ready["site"] = options.siteOut.toStdString();
        } catch (const wltcl::core::InputError& error) {
            std::cerr << "wltcl-sim: " << error.what() << '\n';
            return 2;
        }
    }
    std::cout << ready.dump() << std::endl;  // one line: scripts wait for it before connecting

    wltcl::hardware::quitOnTerminationSignals(application);
    if (options.durationSeconds > 0)
        QTimer::singleShot(static_cast<int>(options.durationSeconds * 1000), &application, &QCoreApplication::quit);
    const int code = QCoreApplication::exec();
    devices.stop();
    return code;
}
