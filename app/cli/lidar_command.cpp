// wltcl-cli lidar: read and change the Lakibeam 1's configuration over its HTTP API.
#include <nlohmann/json.hpp>

#include "cli_command.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/hardware/lidar/lakibeam_config.h"

namespace wltcl::cli {
namespace {

using Json = nlohmann::json;

Json overviewJson(const hardware::LakibeamOverview& o) {
    return {{"scan_frequency_hz", o.scanFrequencyHz},
            {"motor_rpm", o.motorRpm},
            {"laser_enabled", o.laserEnabled},
            {"laser_stopped", o.laserStopped()},
            {"resolution_deg", o.resolutionDegrees},
            {"scan_range_deg", {o.scanStartDegrees, o.scanStopDegrees}},
            {"destination", o.hostAddress.toStdString() + ":" + std::to_string(o.hostPort)}};
}

int fail(const hardware::LakibeamConfigClient& client) {
    printError(client.lastError().toStdString());
    return kFailure;
}

}  // namespace

int runLidar(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Read the LiDAR's configuration (overview JSON); optionally change it first. Configure before "
        "streaming: the sensor's web server drops many requests while it scans, so each is retried."));
    parser.addOption({QStringLiteral("address"), QStringLiteral("The LiDAR, host[:port] (default 192.168.198.2:80)."),
                      QStringLiteral("host")});
    parser.addOption({QStringLiteral("scan-frequency"), QStringLiteral("10, 20, 25 or 30 Hz."), QStringLiteral("hz")});
    parser.addOption({QStringLiteral("laser"), QStringLiteral("on or off."), QStringLiteral("state")});
    parser.addOption({QStringLiteral("scan-range"), QStringLiteral("start,stop in degrees within 45..315."),
                      QStringLiteral("range")});
    parser.addOption({QStringLiteral("output"), QStringLiteral("Write the JSON here."), QStringLiteral("file")});
    if (!parseArguments(parser, arguments, {})) return kBadInput;

    hardware::LakibeamConfigClient::Settings settings;
    const QString address = parser.isSet(QStringLiteral("address")) ? parser.value(QStringLiteral("address"))
                                                                    : QStringLiteral("192.168.198.2");
    settings.base = QUrl(QStringLiteral("http://") + address);
    if (!settings.base.isValid() || settings.base.host().isEmpty()) {
        printError("--address expects host[:port], not '" + address.toStdString() + "'");
        return kBadInput;
    }
    hardware::LakibeamConfigClient client(settings);
    if (parser.isSet(QStringLiteral("laser"))) {
        const QString laser = parser.value(QStringLiteral("laser"));
        if (laser != QLatin1String("on") && laser != QLatin1String("off")) {
            printError("--laser expects on or off, not '" + laser.toStdString() + "'");
            return kBadInput;
        }
        if (!client.setLaserEnabled(laser == QLatin1String("on"))) return fail(client);
    }
    if (parser.isSet(QStringLiteral("scan-frequency"))) {
        bool ok = false;
        const int hertz = parser.value(QStringLiteral("scan-frequency")).toInt(&ok);
        if (!ok || !client.setScanFrequency(hertz)) {
            printError(ok ? client.lastError().toStdString() : "--scan-frequency expects 10, 20, 25 or 30");
            return kBadInput;
        }
    }
    if (parser.isSet(QStringLiteral("scan-range"))) {
        const QStringList parts = parser.value(QStringLiteral("scan-range")).split(QLatin1Char(','));
        bool startOk = false, stopOk = false;
        const int start = parts.value(0).toInt(&startOk), stop = parts.value(1).toInt(&stopOk);
        if (parts.size() != 2 || !startOk || !stopOk || !client.setScanRange(start, stop)) {
            printError(parts.size() == 2 && startOk && stopOk ? client.lastError().toStdString()
                                                               : "--scan-range expects start,stop in degrees, e.g. 45,315");
            return kBadInput;
        }
    }
    const auto overview = client.overview();
    if (!overview) return fail(client);
    try {
        writeOutput(parser.value(QStringLiteral("output")), overviewJson(*overview).dump(2));
    } catch (const core::InputError& error) {
        printError(error.what());
        return kBadInput;
    }
    return kSuccess;
}

}  // namespace wltcl::cli
