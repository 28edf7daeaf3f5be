#include "wltcl/core/world_frame/locate_sweep_plan.h"
#include "wltcl/ui/window/app_settings.h"

#include <QCoreApplication>
#include <QHostAddress>
#include <QSettings>

#include "wltcl/core/common/input_error.h"

namespace wltcl::ui {
namespace {

QString devicesName(AppSettings::Devices devices) {
    switch (devices) {
        case AppSettings::Devices::Real: return QStringLiteral("real");
        case AppSettings::Devices::None: return QStringLiteral("none");
        case AppSettings::Devices::Simulated: break;
    }
    return QStringLiteral("simulated");
}

AppSettings::Devices devicesFromName(const QString& name) {
    if (name == QLatin1String("real")) return AppSettings::Devices::Real;
    if (name == QLatin1String("none")) return AppSettings::Devices::None;
    return AppSettings::Devices::Simulated;
}

}  // namespace

AppSettings AppSettings::load(const QSettings& store) {
    AppSettings s;
    s.devices = devicesFromName(store.value(QStringLiteral("devices/mode"), devicesName(s.devices)).toString());
    s.plcAddress = store.value(QStringLiteral("devices/plc"), s.plcAddress).toString();
    s.lidarPort = static_cast<quint16>(store.value(QStringLiteral("devices/lidar_port"), s.lidarPort).toUInt());
    s.lidarAddress = store.value(QStringLiteral("devices/lidar_address")).toString();
    s.siteFile = store.value(QStringLiteral("devices/site_file"), s.siteFile).toString();
    s.calibrationFile = store.value(QStringLiteral("devices/calibration_file"), s.calibrationFile).toString();
    s.parametersFile = store.value(QStringLiteral("locator/parameters_file"), s.parametersFile).toString();
    s.simulatedSeed = store.value(QStringLiteral("devices/simulated_seed"), QVariant::fromValue(s.simulatedSeed)).toULongLong();
    s.sweepStartDegrees = store.value(QStringLiteral("sweep/start_deg"), s.sweepStartDegrees).toDouble();
    s.sweepEndDegrees = store.value(QStringLiteral("sweep/end_deg"), s.sweepEndDegrees).toDouble();
    s.sweepSpeedDegreesPerSecond = store.value(QStringLiteral("sweep/speed_deg_s"), s.sweepSpeedDegreesPerSecond).toDouble();
    s.sweepDensity = store.value(QStringLiteral("sweep/density"), s.sweepDensity).toString();
    s.resultTarget = store.value(QStringLiteral("results/target")).toString() == QLatin1String("server") ? ResultTarget::OwnServer
                                                                                                      : ResultTarget::Plc;
    s.resultServerAddress = store.value(QStringLiteral("results/server_address"), s.resultServerAddress).toString();
    s.resultServerPort = static_cast<quint16>(store.value(QStringLiteral("results/server_port"), s.resultServerPort).toUInt());
    s.language = store.value(QStringLiteral("language"), s.language).toString();
    s.metres = store.value(QStringLiteral("units"), QStringLiteral("mm")).toString() == QLatin1String("m");
    s.scansKept = store.value(QStringLiteral("scans/kept"), s.scansKept).toInt();
    return s;
}

void AppSettings::save(QSettings& store) const {
    store.setValue(QStringLiteral("devices/mode"), devicesName(devices));
    store.setValue(QStringLiteral("devices/plc"), plcAddress);
    store.setValue(QStringLiteral("devices/lidar_port"), lidarPort);
    store.setValue(QStringLiteral("devices/lidar_address"), lidarAddress);
    store.setValue(QStringLiteral("devices/site_file"), siteFile);
    store.setValue(QStringLiteral("devices/calibration_file"), calibrationFile);
    store.setValue(QStringLiteral("locator/parameters_file"), parametersFile);
    store.setValue(QStringLiteral("devices/simulated_seed"), QVariant::fromValue(simulatedSeed));
    store.setValue(QStringLiteral("sweep/start_deg"), sweepStartDegrees);
    store.setValue(QStringLiteral("sweep/end_deg"), sweepEndDegrees);
    store.setValue(QStringLiteral("sweep/speed_deg_s"), sweepSpeedDegreesPerSecond);
    store.setValue(QStringLiteral("sweep/density"), sweepDensity);
    store.setValue(QStringLiteral("results/target"), resultTarget == ResultTarget::OwnServer ? QStringLiteral("server") : QStringLiteral("plc"));
    store.setValue(QStringLiteral("results/server_address"), resultServerAddress);
    store.setValue(QStringLiteral("results/server_port"), resultServerPort);
    store.setValue(QStringLiteral("language"), language);
    store.setValue(QStringLiteral("units"), metres ? QStringLiteral("m") : QStringLiteral("mm"));
    store.setValue(QStringLiteral("scans/kept"), scansKept);
    store.sync();
}

std::optional<hardware::PlcClient::Settings> AppSettings::plc() const {
    return hardware::parsePlcAddress(plcAddress.toStdString());
}

core::LocatorParameters AppSettings::locatorParameters() const {
    if (parametersFile.isEmpty()) return {};
    return core::loadLocatorParameters(parametersFile.toStdString());
}

QString AppSettings::problem() const {
    if (scansKept < 0 || scansKept > 100000)
        return QCoreApplication::translate("wltcl::ui::AppSettings", "The number of scans kept must be 0-100000 (0 keeps none)");
    if (!parametersFile.isEmpty()) {
        try {
            locatorParameters();
        } catch (const core::InputError& error) {
            return QString::fromStdString(error.what());
        }
    }
    if (!lidarAddress.isEmpty() && QHostAddress(lidarAddress).isNull())
        return QCoreApplication::translate("wltcl::ui::AppSettings",
                                           "The LiDAR address must be an IP address, or empty to accept any sender");
    if (devices == Devices::Real && !plc())
        return QCoreApplication::translate("wltcl::ui::AppSettings", "The PLC address must be an IPv4 address with an optional port, e.g. 192.168.0.10:502");
    if (!(sweepEndDegrees > sweepStartDegrees))
        return QCoreApplication::translate("wltcl::ui::AppSettings", "The sweep must end above its start angle");
    if (!(sweepSpeedDegreesPerSecond > 0.0))
        return QCoreApplication::translate("wltcl::ui::AppSettings", "The sweep speed must be above 0");
    if (sweepDensity != QLatin1String("fixed") && !core::sweepDensityNamed(sweepDensity.toStdString()))
        return QCoreApplication::translate("wltcl::ui::AppSettings", "The Locate truck sweep must be fine, fast or fixed, not '%1'")
            .arg(sweepDensity);
    return {};
}

}  // namespace wltcl::ui
