// The device half of the main window: connecting the devices, Scan, and Locate truck on them.
#include <QDateTime>
#include <QDir>
#include <QSettings>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>

#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/geometry/cloud_transform.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/hardware/common/pc_clock.h"
#include "wltcl/hardware/lidar/lakibeam_receiver.h"
#include "wltcl/hardware/plc/plc_link.h"
#include "wltcl/ui/jobs/qt_progress.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/window/device_session.h"
#include "wltcl/ui/history/scan_archive.h"
#include "wltcl/ui/window/device_status_dock.h"
#include "wltcl/ui/window/main_window.h"
#include "wltcl/ui/window/result_dock.h"
#include "wltcl/ui/window/settings_dialog.h"
#include "wltcl/ui/window/calibration_wizard.h"
#include "wltcl/ui/window/site_setup_dialog.h"

namespace wltcl::ui {
namespace {

// The device dock's LiDAR line, read from the receiver (which is thread-safe).
void feedLidarCounters(DeviceStatusDock* dock, DeviceSession* devices) {
    if (!devices->lidar()) return dock->setLidarSource({});
    dock->setLidarSource([devices] {
        DeviceStatusDock::LidarCounters counters;
        const hardware::LakibeamReceiver* lidar = devices->lidar();
        if (!lidar) return counters;
        const auto statistics = lidar->statistics();
        counters.packets = statistics.packets;
        counters.lost = statistics.lostPackets;
        counters.malformed = statistics.malformed;
        const std::uint64_t last = lidar->lastPacketPcUs(), now = hardware::pcClockMicroseconds();
        counters.microsecondsSinceLastPacket = last == 0 ? 0 : std::max<std::uint64_t>(1, now - std::min(now, last));
        return counters;
    });
}

// What the PLC link tells the operator: a loss, a job that threw, and the STOP owed after either.
template <typename Log>
void logLinkEvents(QObject* context, hardware::PlcLink* link, Log log) {
    QObject::connect(link, &hardware::PlcLink::linkLost, context,
                     [log](const QString& reason) { log(QObject::tr("PLC lost: %1").arg(reason), LogDock::Level::Warning); },
                     Qt::QueuedConnection);
    QObject::connect(link, &hardware::PlcLink::jobFailed, context,
                     [log](const QString& what) {
                         log(QObject::tr("A job on the PLC failed (%1): the platform is being stopped").arg(what), LogDock::Level::Error);
                     },
                     Qt::QueuedConnection);
    QObject::connect(link, &hardware::PlcLink::platformStopped, context,
                     [log](bool acknowledged, const QString& detail) {
                         log(QObject::tr("Platform: %1").arg(detail), acknowledged ? LogDock::Level::Warning : LogDock::Level::Error);
                     },
                     Qt::QueuedConnection);
}

}  // namespace

void MainWindow::connectPlc(const hardware::PlcClient::Settings& settings, quint16 lidarPort, const QString& lidarAddress) {
    QString problem;
    if (!devices_->connectDevices(settings, lidarPort, lidarAddress, &problem)) log(problem);
    deviceDock_->attach(devices_->link(), devices_->description());
    feedLidarCounters(deviceDock_, devices_);
    const QString where = devices_->description();
    logLinkEvents(this, devices_->link(), [this](const QString& message, LogDock::Level level) { log(message, level); });
    connect(devices_->link(), &hardware::PlcLink::linkRestored, this, [this, where] { log(tr("Connected to %1").arg(where)); },
            Qt::QueuedConnection);
    updateActionStates();
}

bool MainWindow::connectSimulatedDevices(std::uint64_t seed) {
    QString problem;
    const bool started = devices_->connectSimulated(seed, &problem);
    if (!problem.isEmpty()) log(problem);
    if (!started) return false;
    deviceDock_->attach(devices_->link(), devices_->description());
    feedLidarCounters(deviceDock_, devices_);
    logLinkEvents(this, devices_->link(), [this](const QString& message, LogDock::Level level) { log(message, level); });
    log(tr("Simulated loading bay %1 started; its site was commissioned from a sweep of the cleared bay").arg(seed));
    updateActionStates();
    return true;
}

bool MainWindow::loadSiteFile(const QString& path) {
    QString problem;
    if (!devices_->loadSite(path, &problem)) {
        reportError(tr("Cannot load site"), problem);
        return false;
    }
    log(tr("Site %1 loaded").arg(path));
    updateActionStates();
    return true;
}

bool MainWindow::applySettings(const AppSettings& settings) {
    if (isBusy()) return false;
    settings_ = settings;
    resultDock_->setMetres(settings.metres);
    bool ok = true;
    try {
        locatorParameters_ = settings.locatorParameters();
        if (!settings.parametersFile.isEmpty()) log(tr("Locator parameters from %1").arg(settings.parametersFile));
    } catch (const core::InputError& error) {
        // The defaults rather than no locating at all; the operator is told which file is wrong.
        locatorParameters_ = {};
        log(tr("Locator parameters: %1; the defaults are used").arg(QString::fromStdString(error.what())),
            LogDock::Level::Error);
        ok = false;
    }
    devices_->setLocatorParameters(locatorParameters_);
    switch (settings.devices) {
        case AppSettings::Devices::Real: connectPlc(*settings.plc(), settings.lidarPort, settings.lidarAddress); break;
        case AppSettings::Devices::Simulated: ok = connectSimulatedDevices(settings.simulatedSeed); break;
        case AppSettings::Devices::None:
            devices_->disconnectDevices();
            deviceDock_->attach(nullptr, {});
            deviceDock_->setLidarSource({});
            break;
    }
    // "fixed" names no density: the speed above stays.
    devices_->setSweep(settings.sweepStartDegrees, settings.sweepEndDegrees, settings.sweepSpeedDegreesPerSecond,
                       core::sweepDensityNamed(settings.sweepDensity.toStdString()));
    if (!settings.calibrationFile.isEmpty() && settings.devices == AppSettings::Devices::Real) {
        QString problem;
        if (devices_->loadCalibration(settings.calibrationFile, &problem)) log(tr("Calibration %1 in use").arg(settings.calibrationFile));
        else ok = (log(tr("Calibration: %1").arg(problem)), false);
    }
    if (!settings.siteFile.isEmpty() && settings.devices != AppSettings::Devices::None) ok = loadSiteFile(settings.siteFile) && ok;
    if (settings.resultTarget == AppSettings::ResultTarget::OwnServer) {
        QString problem;
        if (devices_->serveResults(settings.resultServerAddress, settings.resultServerPort, &problem))
            log(tr("Results are served on %1:%2 (Modbus TCP)").arg(settings.resultServerAddress).arg(devices_->resultServerPort()));
        else
            ok = (log(problem), false);
    } else {
        devices_->publishToPlc();
    }
    updateActionStates();
    return ok;
}

void MainWindow::showSettings() {
    if (isBusy()) return;
    SettingsDialog dialog(settings_, this);
    if (dialog.exec() != QDialog::Accepted) return;
    const AppSettings chosen = dialog.settings();
    QSettings store;
    chosen.save(store);
    if (chosen.language != settings_.language) log(tr("The language changes at the next start"));
    applySettings(chosen);
}

void MainWindow::showSiteSetup() {
    if (isBusy()) return;
    SiteSetupDialog dialog(*lastScene_, this, devices_->link() ? devices_ : nullptr);
    if (dialog.exec() != QDialog::Accepted || dialog.savedPath().isEmpty()) return;
    log(tr("Site saved to %1").arg(dialog.savedPath()));
    settings_.siteFile = dialog.savedPath();
    QSettings store;
    settings_.save(store);
    if (devices_->link()) loadSiteFile(dialog.savedPath());
}

void MainWindow::showCalibrationWizard() {
    if (isBusy()) return;
    CalibrationWizard wizard(devices_, this);
    if (wizard.exec() != QDialog::Accepted || wizard.savedPath().isEmpty()) return;
    log(tr("Calibration saved to %1").arg(wizard.savedPath()));
    settings_.calibrationFile = wizard.savedPath();
    QSettings store;
    settings_.save(store);
    QString problem;
    if (settings_.devices == AppSettings::Devices::Real && !devices_->loadCalibration(wizard.savedPath(), &problem)) log(problem);
}

void MainWindow::scan() {
    if (isBusy() || !devices_->notReadyReason(false).isEmpty()) return;
    startProgress();
    log(tr("Scanning with %1").arg(devices_->description()));
    devices_->start(false, progress_);
    updateActionStates();
}

void MainWindow::whenDevicesReady(bool locate, const std::function<void()>& action) {
    if (devices_->notReadyReason(locate).isEmpty() || !devices_->link()) return action();
    auto waiting = std::make_shared<QMetaObject::Connection>();
    auto timer = new QTimer(this);
    timer->setSingleShot(true);
    *waiting = connect(devices_, &DeviceSession::readinessChanged, this, [this, locate, action, waiting, timer] {
        if (!devices_->notReadyReason(locate).isEmpty()) return;
        disconnect(*waiting);
        timer->deleteLater();
        action();
    });
    connect(timer, &QTimer::timeout, this, [this, locate, action, waiting, timer] {
        disconnect(*waiting);
        timer->deleteLater();
        log(tr("Devices not ready after 15 s: %1").arg(devices_->notReadyReason(locate)));
        action();  // runs what it can, and says why not
    });
    timer->start(15'000);
}

void MainWindow::locateWhenReady() {
    whenDevicesReady(true, [this] {
        if (!devices_->notReadyReason(true).isEmpty() && cloud_->empty()) return emit locateFinished(false);
        locateTruck();
    });
}

void MainWindow::scanWhenReady() {
    whenDevicesReady(false, [this] {
        if (!devices_->notReadyReason(false).isEmpty()) return emit scanFinished(false);
        scan();
    });
}

// Keeps a scanned cloud in the data directory, so the history can open it again; the archive
// bounds how many are kept and keeps the disk from filling.
QString MainWindow::keepScanCloud(const core::Cloud& cloud) {
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/scans");
    QString problem;
    const QString path = ScanArchive(folder, settings_.scansKept).keep(cloud, &problem);
    if (!problem.isEmpty()) log(tr("Cannot keep the scan: %1").arg(problem), LogDock::Level::Warning);
    return path;
}

void MainWindow::onDeviceJobDone(const DeviceJobResult& job) {
    progressBar_->hide();
    cancelButton_->hide();
    updateActionStates();
    const hardware::LocateTruckOutcome& outcome = job.outcome;
    const hardware::ScanOutcome& scan = outcome.scan;
    if (scan.state != hardware::SweepState::Done) {
        const QString reason = QString::fromStdString(scan.reason);
        const bool cancelled = scan.state == hardware::SweepState::Cancelled;
        const QString message = cancelled ? tr("Scan cancelled") : tr("Scan failed: %1").arg(reason);
        if (job.locate) log(tr("The robot was sent \"no result\""), LogDock::Level::Warning);
        if (!cancelled) deviceDock_->showFault(reason);
        cancelled ? (statusBar()->showMessage(message), log(message)) : reportError(tr("Scan failed"), reason);
        job.locate ? emit locateFinished(false) : emit scanFinished(false);
        return;
    }
    if (!job.planSummary.empty()) log(tr("Plan from the site: %1").arg(QString::fromStdString(job.planSummary)));
    log((job.planFromSite ? tr("Sweep %1-%2 deg at %3 deg/s, the angles that see the parking area; %4 s from press to result")
                          : tr("Sweep %1-%2 deg at %3 deg/s; %4 s from press to result"))
            .arg(job.plan.startMdeg / 1000.0, 0, 'f', 1)
            .arg(job.plan.endMdeg / 1000.0, 0, 'f', 1)
            .arg(job.plan.speedMdps / 1000.0, 0, 'f', 1)
            .arg(job.seconds, 0, 'f', 1));
    log(tr("Scan %1: %n points from %2 lines (%3 off cruise speed, left out), cloud ready %4 ms after the last line", nullptr,
           static_cast<int>(scan.cloud.size()))
            .arg(scan.sweepId)
            .arg(scan.linesKept)
            .arg(scan.linesOffSpeed)
            .arg(scan.lastLineToCloudMs, 0, 'f', 0));
    if (scan.platformUnsteady)
        log(tr("The platform did not turn steadily: %1 of %2 lines were taken off its cruise speed and left out. "
               "Check the drive's speed control.")
                .arg(scan.linesOffSpeed)
                .arg(scan.linesOffSpeed + scan.linesKept),
            LogDock::Level::Warning);
    *lastScene_ = scan.cloud;
    const auto& site = devices_->site();
    const core::Cloud shown = !job.locate && site ? core::transformCloud(scan.cloud, site->worldFromPlatform) : job.locate ? outcome.vehicle : scan.cloud;
    *cloud_ = shown;
    cloudPath_ = keepScanCloud(shown);
    view_->showCloud(*cloud_);
    if (site) view_->showSite(*site);  // the scene and the vehicle are both shown in the world frame
    resultDock_->clear();
    emit cloudLoaded(static_cast<int>(cloud_->size()));
    if (!job.locate) {
        statusBar()->showMessage(tr("Scan done: %n points", nullptr, static_cast<int>(scan.cloud.size())));
        updateActionStates();
        emit scanFinished(true);
        return;
    }
    if (outcome.publishFailed) log(tr("The result could not be written to the PLC"), LogDock::Level::Error);
    if (!outcome.result) {
        core::LocatorResult empty;
        empty.reason = outcome.summary;
        empty.pointsIn = outcome.vehicle.size();
        showLocatorResult(empty, cloudPath_);
        emit locateFinished(false);
        return;
    }
    showLocatorResult(*outcome.result, cloudPath_);
    if (outcome.result->located() && !outcome.publishFailed) log(tr("Corners sent to the robot (scan %1)").arg(scan.sweepId));
    emit locateFinished(outcome.result->located());
}

}  // namespace wltcl::ui
