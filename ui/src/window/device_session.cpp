#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/ui/window/device_session.h"

#include <chrono>
#include <cmath>

#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/world_frame/board_detail_plan.h"
#include "wltcl/hardware/lidar/lakibeam_receiver.h"
#include "wltcl/hardware/plc/plc_link.h"
#include "wltcl/hardware/publishing/plc_result_publisher.h"
#include "wltcl/hardware/publishing/result_server.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/hardware/sweep/board_detail_sweep.h"
#include "wltcl/ui/jobs/qt_progress.h"

namespace wltcl::ui {

DeviceSession::DeviceSession(QObject* parent) : QObject(parent) {}

DeviceSession::~DeviceSession() {
    stop();
    resultServer_.reset();
}

void DeviceSession::disconnectDevices() {
    stop();
    site_.reset();
    description_.clear();
    emit readinessChanged();
}

bool DeviceSession::serveResults(const QString& address, quint16 port, QString* problem) {
    if (busy_) return false;
    auto server = std::make_unique<hardware::ResultServer>();
    if (!server->start(address.toStdString(), port)) {
        if (problem) *problem = tr("Result server %1:%2: %3").arg(address).arg(port).arg(QString::fromStdString(server->error()));
        return false;
    }
    resultServer_ = std::move(server);
    return true;
}

void DeviceSession::publishToPlc() {
    if (!busy_) resultServer_.reset();
}

int DeviceSession::resultServerPort() const { return resultServer_ ? resultServer_->port() : 0; }

void DeviceSession::setSweep(double startDegrees, double endDegrees, double speedDegreesPerSecond,
                             std::optional<core::SweepDensity> locateDensity) {
    if (simulated_) return;
    locateDensity_ = locateDensity;
    scanSettings_.plan.startMdeg = static_cast<std::int32_t>(std::lround(startDegrees * 1000));
    scanSettings_.plan.endMdeg = static_cast<std::int32_t>(std::lround(endDegrees * 1000));
    scanSettings_.plan.speedMdps = static_cast<std::int32_t>(std::lround(speedDegreesPerSecond * 1000));
    scanSettings_.plan.accelerationMdps2 = std::max(30'000, scanSettings_.plan.speedMdps * 4);
}

void DeviceSession::stop() {
    link_.reset();  // joins the worker, and with it any job
    lidar_.reset();
    simulated_.reset();
    linkUp_ = false;
}

void DeviceSession::attachLink(const hardware::PlcClient::Settings& plc) {
    link_ = std::make_unique<hardware::PlcLink>(plc);
    description_ = QStringLiteral("%1:%2").arg(QString::fromStdString(plc.address)).arg(plc.port);
    connect(link_.get(), &hardware::PlcLink::linkRestored, this, [this] {
        linkUp_ = true;
        // At start-up and after every reconnect the PLC's block R may still hold an earlier
        // truck's corners (hardware-interface.md 3.4): invalidate it before anything else runs.
        if (link_) link_->post([](hardware::PlcClient& plc) { hardware::PlcResultPublisher(plc).begin(); });
        emit readinessChanged();
    }, Qt::QueuedConnection);
    connect(link_.get(), &hardware::PlcLink::linkLost, this, [this] {
        linkUp_ = false;
        emit readinessChanged();
    }, Qt::QueuedConnection);
    link_->start();
}

bool DeviceSession::connectDevices(const hardware::PlcClient::Settings& plc, quint16 lidarPort, const QString& lidarAddress,
                                   QString* problem) {
    stop();
    lidar_ = std::make_unique<hardware::LakibeamReceiver>();
    if (!lidarAddress.isEmpty()) lidar_->setSensorAddress(QHostAddress(lidarAddress));
    lidarConfiguration_ = lidarAddress.isEmpty() ? QStringLiteral("192.168.198.2") : lidarAddress;  // its factory address
    lidarProblem_.clear();
    if (!lidar_->start(QHostAddress::Any, lidarPort)) {
        lidarProblem_ = tr("LiDAR receiver: %1").arg(lidar_->errorString());
        if (problem) *problem = lidarProblem_;
    }
    attachLink(plc);
    scanSettings_ = {};
    emit readinessChanged();
    return lidarProblem_.isEmpty();
}

bool DeviceSession::connectSimulated(std::uint64_t seed, QString* problem) {
    stop();
    lidar_ = std::make_unique<hardware::LakibeamReceiver>();
    lidarProblem_.clear();
    lidar_->setSensorAddress(QHostAddress::LocalHost);  // the simulated LiDAR sends from here
    if (!lidar_->start(QHostAddress::LocalHost, 0)) {
        if (problem) *problem = tr("LiDAR receiver: %1").arg(lidar_->errorString());
        lidar_.reset();
        return false;
    }
    simulated_ = std::make_unique<hardware::SimulatedDevices>();
    hardware::SimulatedDevices::Settings settings;
    settings.seed = seed;
    settings.lidarPort = lidar_->boundPort();
    if (!simulated_->start(settings)) {
        if (problem) *problem = QString::fromStdString(simulated_->error());
        stop();
        return false;
    }
    try {
        site_ = core::commissionSite(simulated_->bay(), seed);
    } catch (const core::InputError& error) {
        if (problem) *problem = tr("Simulated site: %1").arg(QString::fromUtf8(error.what()));
        site_.reset();
    }
    lidarConfiguration_ = QStringLiteral("127.0.0.1:%1").arg(simulated_->lidarHttpPort());
    hardware::PlcClient::Settings plc;
    plc.port = simulated_->plcPort();
    attachLink(plc);
    scanSettings_ = {};
    scanSettings_.plan.speedMdps = 30'000;
    scanSettings_.plan.accelerationMdps2 = 120'000;
    description_ = tr("simulated bay %1 (PLC %2)").arg(seed).arg(description_);
    emit readinessChanged();
    return true;
}

bool DeviceSession::loadSite(const QString& path, QString* problem) {
    try {
        site_ = core::loadSite(path.toStdString());
    } catch (const core::InputError& error) {
        if (problem) *problem = QString::fromUtf8(error.what());
        return false;
    }
    emit readinessChanged();
    return true;
}

bool DeviceSession::loadCalibration(const QString& path, QString* problem) {
    try {
        scanSettings_.mounting = core::loadCalibration(path.toStdString()).mounting;
    } catch (const core::InputError& error) {
        if (problem) *problem = QString::fromUtf8(error.what());
        return false;
    }
    return true;
}

QString DeviceSession::notReadyReason(bool locate) const {
    if (!link_) return tr("No devices connected: start with a PLC address or the simulated bay");
    if (busy_) return tr("A scan is running");
    if (!lidar_ || !lidarProblem_.isEmpty()) return lidarProblem_.isEmpty() ? tr("No LiDAR receiver") : lidarProblem_;
    if (!linkUp_) return tr("The PLC at %1 is not connected").arg(description_);
    if (locate && !site_) return tr("No site set up: load a site file first");
    return {};
}

bool DeviceSession::start(bool locate, QtProgress* progress) {
    if (!notReadyReason(locate).isEmpty()) return false;
    busy_ = true;
    emit readinessChanged();
    auto settings = scanSettings_;
    const auto site = site_;
    const auto parameters = locatorParameters_;
    bool planFromSite = false;
    std::string planSummary;
    if (locate && site) {
        // Locate truck sweeps only the angles that see the parking area, within the configured sweep,
        // and, with a density, at the fastest speed that keeps it (issue 14).
        const core::LocateSweepPlan located =
            locateDensity_ ? core::planLocateSweep(*site, settings.mounting, *locateDensity_)
                           : core::planLocateSweepAt(*site, settings.mounting, settings.plan.speedMdps / 1000.0, core::SweepDensity{});
        const hardware::SweepPlan following = hardware::followingLocatePlan(settings.plan, located);
        planFromSite = following.startMdeg != settings.plan.startMdeg || following.endMdeg != settings.plan.endMdeg || locateDensity_;
        settings.plan = following;
        planSummary = located.summary();
    }
    hardware::LakibeamReceiver* lidar = lidar_.get();
    hardware::ResultServer* server = resultServer_.get();
    const auto pressed = std::chrono::steady_clock::now();
    link_->post([this, locate, settings, site, parameters, lidar, server, progress, planFromSite, planSummary, pressed](hardware::PlcClient& plc) {
        auto result = std::make_shared<DeviceJobResult>();
        result->locate = locate;
        result->plan = settings.plan;
        result->planFromSite = planFromSite;
        result->planSummary = planSummary;
        hardware::SweepOrchestrator orchestrator(*lidar, settings, [this](hardware::SweepState state, const std::string& detail) {
            const QString name = QString::fromUtf8(hardware::toString(state)), text = QString::fromStdString(detail);
            QMetaObject::invokeMethod(this, [this, name, text] { emit sweepStateChanged(name, text); }, Qt::QueuedConnection);
        });
        const auto finish = [this, result, pressed] {
            result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - pressed).count();
            QMetaObject::invokeMethod(this, [this, result] {
                busy_ = false;
                emit jobFinished(result);
                emit readinessChanged();
            }, Qt::QueuedConnection);
        };
        try {
            if (locate) {
                hardware::PlcResultPublisher plcPublisher(plc);
                const bool publish = server || plcPublisher.begin();
                hardware::ResultPublisher* publisher = server ? static_cast<hardware::ResultPublisher*>(server) : &plcPublisher;
                result->outcome = hardware::locateTruck(plc, orchestrator, *site, core::CompartmentLocator(parameters),
                                                        publish ? publisher : nullptr, *progress);
                if (!publish) result->outcome.publishFailed = true;
            } else {
                // A plain scan makes the corners in block R stale too.
                if (server) server->publishNoResult(hardware::ResultStatus::None, 0);
                else hardware::PlcResultPublisher(plc).begin();
                result->outcome.scan = orchestrator.run(plc, *progress);
            }
        } catch (const std::exception& error) {
            // The operator is told and the job ends; the link, to which it is passed on, stops
            // the platform and invalidates nothing more (block R was set to "no result" as the
            // sweep began).
            result->outcome.scan.state = hardware::SweepState::Fault;
            result->outcome.scan.reason = std::string("internal error: ") + error.what();
            finish();
            throw;
        }
        finish();
    });
    return true;
}

bool DeviceSession::recordCalibrationSweep(QtProgress* progress) {
    if (!notReadyReason(false).isEmpty()) return false;
    busy_ = true;
    emit readinessChanged();
    hardware::ScanSettings settings = scanSettings_;
    settings.mounting = {};  // the calibration starts from the nominal mounting
    settings.plan.startMdeg = 0;
    settings.plan.endMdeg = 360'000;
    settings.plan.speedMdps = simulated_ ? 30'000 : 7'500;  // the simulated bay: a quick turn
    settings.plan.accelerationMdps2 = simulated_ ? 120'000 : 30'000;
    hardware::LakibeamReceiver* lidar = lidar_.get();
    hardware::ResultServer* server = resultServer_.get();
    link_->post([this, settings, lidar, server, progress](hardware::PlcClient& plc) {
        // The calibration sweep moves the platform under the truck's old corners: invalidate them.
        if (server) server->publishNoResult(hardware::ResultStatus::None, 0);
        else hardware::PlcResultPublisher(plc).begin();
        hardware::SweepOrchestrator orchestrator(*lidar, settings);
        hardware::ScanOutcome outcome;
        try {
            outcome = orchestrator.run(plc, *progress);
        } catch (const std::exception& error) {
            // Told like any failed sweep; the link, to which it is passed on, stops the platform.
            const QString reason = QStringLiteral("internal error: ") + QString::fromUtf8(error.what());
            QMetaObject::invokeMethod(this, [this, reason] {
                busy_ = false;
                emit recordingFailed(reason);
                emit readinessChanged();
            }, Qt::QueuedConnection);
            throw;
        }
        auto sweep = std::make_shared<core::RawSweep>(std::move(outcome.raw));
        const bool done = outcome.state == hardware::SweepState::Done;
        const QString reason = QString::fromStdString(outcome.reason);
        QMetaObject::invokeMethod(this, [this, sweep, done, reason] {
            busy_ = false;
            done ? emit sweepRecorded(sweep) : emit recordingFailed(reason);
            emit readinessChanged();
        }, Qt::QueuedConnection);
    });
    return true;
}

bool DeviceSession::sweepBoardsInDetail(const std::vector<Eigen::AlignedBox3d>& boxes, QtProgress* progress) {
    if (!notReadyReason(false).isEmpty() || boxes.empty()) return false;
    busy_ = true;
    emit readinessChanged();
    hardware::BoardDetailSettings settings;
    settings.scan = scanSettings_;
    if (simulated_) settings.stepDegrees = 0.3;  // the simulated bay: a quick look, the same path
    hardware::LakibeamConfigClient::Settings http;
    http.base = QUrl(QStringLiteral("http://") + lidarConfiguration_);
    hardware::LakibeamReceiver* lidar = lidar_.get();
    hardware::ResultServer* server = resultServer_.get();
    link_->post([this, settings, http, boxes, lidar, server, progress](hardware::PlcClient& plc) {
        std::shared_ptr<core::Cloud> cloud;
        QString reason, summary;
        try {
            // The platform moves under the truck's old corners: invalidate them.
            if (server) server->publishNoResult(hardware::ResultStatus::None, 0);
            else hardware::PlcResultPublisher(plc).begin();
            hardware::LakibeamConfigClient configuration(http);
            hardware::BoardDetailOutcome outcome =
                hardware::sweepBoardsInDetail(plc, *lidar, &configuration, boxes, settings, *progress);
            double span = 0.0;
            for (const auto& window : outcome.windows) span += window.span();
            summary = tr("Board detail sweep: %1 windows, %2 deg in %3 s, %4 points")
                          .arg(outcome.windowsSwept)
                          .arg(span, 0, 'f', 1)
                          .arg(outcome.seconds, 0, 'f', 0)
                          .arg(outcome.cloud.size());
            if (outcome.completed) cloud = std::make_shared<core::Cloud>(std::move(outcome.cloud));
            else reason = QString::fromStdString(outcome.reason);
        } catch (const std::exception& error) {
            reason = QString::fromUtf8(error.what());
        }
        QMetaObject::invokeMethod(this, [this, cloud, reason, summary] {
            busy_ = false;
            cloud ? emit boardsSwept(cloud, summary) : emit boardSweepFailed(reason);
            emit readinessChanged();
        }, Qt::QueuedConnection);
    });
    return true;
}

}  // namespace wltcl::ui
