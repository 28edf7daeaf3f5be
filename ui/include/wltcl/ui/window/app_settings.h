#pragma once

#include <QString>

#include <cstdint>
#include <optional>

#include "wltcl/core/keypoints/locator_parameters.h"
#include "wltcl/hardware/plc/plc_client.h"

class QSettings;

namespace wltcl::ui {

// What the operator application is set up with, persisted with QSettings (docs/user-guide.md):
// which devices, where they are, the site file, the sweep, where results go, the language.
struct AppSettings {
    enum class Devices { Simulated, Real, None };
    enum class ResultTarget { Plc, OwnServer };

    Devices devices = Devices::Simulated;  // a new installation shows the simulated bay
    QString plcAddress = QStringLiteral("192.168.0.10:502");
    quint16 lidarPort = 2368;
    QString lidarAddress;                   // only packets from this sender; empty: any sender
    QString siteFile;                       // empty: none (the simulated bay brings its own)
    QString calibrationFile;                // empty: the nominal mounting
    QString parametersFile;                 // empty: the locator's defaults (docs/parameters.md)
    std::uint64_t simulatedSeed = 1;
    double sweepStartDegrees = 0.0, sweepEndDegrees = 180.0, sweepSpeedDegreesPerSecond = 7.5;
    // How Locate truck sweeps with a site: "fine" or "fast" plan the speed from the line spacing
    // the locator needs at the parking area's far corner (core::SweepDensity); "fixed" keeps the
    // speed above.
    QString sweepDensity = QStringLiteral("fine");
    ResultTarget resultTarget = ResultTarget::Plc;
    QString resultServerAddress = QStringLiteral("127.0.0.1");
    quint16 resultServerPort = 1502;
    QString language = QStringLiteral("en");
    bool metres = false;                    // corners on screen in metres instead of millimetres
    int scansKept = 500;                    // newest scanned clouds kept for the history; 0: none

    static AppSettings load(const QSettings& store);
    void save(QSettings& store) const;

    // Why these settings cannot be used, in words; empty when they can.
    QString problem() const;
    std::optional<hardware::PlcClient::Settings> plc() const;
    // The locator parameters of parametersFile, or the defaults; throws core::InputError naming
    // the file and the key.
    core::LocatorParameters locatorParameters() const;
};

}  // namespace wltcl::ui
