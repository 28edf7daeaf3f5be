#pragma once

#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/common/point_types.h"

#include "wltcl/core/keypoints/locator_parameters.h"
#include "wltcl/core/world_frame/locate_sweep_plan.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/hardware/plc/plc_client.h"
#include "wltcl/hardware/sweep/truck_locating.h"

namespace wltcl::hardware {
class LakibeamReceiver;
class PlcLink;
class ResultServer;
class SimulatedDevices;
}  // namespace wltcl::hardware

namespace wltcl::ui {

class QtProgress;

// What one press of Scan or Locate truck produced.
struct DeviceJobResult {
    bool locate = false;                  // scan and locate, or scan only
    hardware::LocateTruckOutcome outcome; // outcome.scan always; the rest when locating
    hardware::SweepPlan plan;             // what the platform was asked to sweep
    bool planFromSite = false;            // narrowed to the angles that see the parking area
    std::string planSummary;              // the site's plan in words, when planned from the site
    double seconds = 0.0;                 // press to result
};

// The devices behind the window: the PLC link (its own worker thread), the LiDAR receiver, the
// site, and, without hardware, the simulated loading bay on loopback. Scans run as jobs on the
// PLC worker, so one Modbus connection serves polling and sweeping, and never on the GUI thread.
class DeviceSession : public QObject {
    Q_OBJECT
public:
    explicit DeviceSession(QObject* parent = nullptr);
    ~DeviceSession() override;

    // Real devices: the PLC at `plc`, the LiDAR sending to UDP `lidarPort` on this PC.
    // With `lidarAddress` set, only packets from it are taken.
    bool connectDevices(const hardware::PlcClient::Settings& plc, quint16 lidarPort, const QString& lidarAddress,
                        QString* problem);
    // The simulated bay (truck `seed`) on loopback, commissioned as an engineer would, with a
    // quick 30 deg/s sweep so a first look takes seconds.
    bool connectSimulated(std::uint64_t seed, QString* problem);
    bool loadSite(const QString& path, QString* problem);
    // No devices (open clouds only).
    void disconnectDevices();
    // Results go to our own Modbus TCP server at address:port instead of the PLC's block R.
    bool serveResults(const QString& address, quint16 port, QString* problem);
    void publishToPlc();
    int resultServerPort() const;
    // The LiDAR's mounting from a calibration file (wltcl-cli calibrate or the wizard).
    bool loadCalibration(const QString& path, QString* problem);
    // The sweep for real devices (the simulated bay keeps its quick 30 deg/s).
    // With a density, Locate truck plans its speed from the site (core::planLocateSweep).
    void setSweep(double startDegrees, double endDegrees, double speedDegreesPerSecond,
                  std::optional<core::SweepDensity> locateDensity = std::nullopt);

    hardware::PlcLink* link() const { return link_.get(); }
    hardware::LakibeamReceiver* lidar() const { return lidar_.get(); }
    QString description() const { return description_; }
    bool simulated() const { return simulated_ != nullptr; }
    // The simulated bay behind the session (null with real devices): tests inject faults here.
    hardware::SimulatedDevices* simulatedDevices() const { return simulated_.get(); }
    const std::optional<core::Site>& site() const { return site_; }
    hardware::ScanSettings& scanSettings() { return scanSettings_; }
    void setLocatorParameters(const core::LocatorParameters& parameters) { locatorParameters_ = parameters; }
    bool busy() const { return busy_; }
    bool linkUp() const { return linkUp_; }

    // Why Scan (locate = false) or Locate truck cannot run now; empty when it can.
    QString notReadyReason(bool locate) const;
    // Starts a job; its end arrives as jobFinished. False when not ready.
    bool start(bool locate, QtProgress* progress);
    // A full-turn board sweep for the calibration (0-360 deg at 7.5 deg/s with the nominal
    // mounting); the raw sweep arrives as sweepRecorded, or the reason as recordingFailed.
    bool recordCalibrationSweep(QtProgress* progress);
    // The site step's board detail sweep (issue 13): the LiDAR at 10 Hz, the platform across the
    // boxes' windows only (platform frame); the accumulated cloud arrives as boardsSwept, or the
    // reason as boardSweepFailed.
    bool sweepBoardsInDetail(const std::vector<Eigen::AlignedBox3d>& boxes, QtProgress* progress);

signals:
    void jobFinished(std::shared_ptr<const wltcl::ui::DeviceJobResult> result);
    void sweepStateChanged(const QString& state, const QString& detail);
    void readinessChanged();
    void sweepRecorded(std::shared_ptr<const wltcl::core::RawSweep> sweep);
    void recordingFailed(const QString& reason);
    void boardsSwept(std::shared_ptr<const wltcl::core::Cloud> cloud, const QString& summary);
    void boardSweepFailed(const QString& reason);

private:
    void attachLink(const hardware::PlcClient::Settings& plc);
    void stop();

    std::unique_ptr<hardware::SimulatedDevices> simulated_;  // outlives the link and receiver
    std::unique_ptr<hardware::LakibeamReceiver> lidar_;
    std::unique_ptr<hardware::PlcLink> link_;
    std::unique_ptr<hardware::ResultServer> resultServer_;  // used from the PLC worker during jobs
    std::optional<core::Site> site_;
    hardware::ScanSettings scanSettings_;
    std::optional<core::SweepDensity> locateDensity_;
    core::LocatorParameters locatorParameters_;
    QString description_, lidarProblem_;
    QString lidarConfiguration_;  // host[:port] of the LiDAR's HTTP API
    std::atomic<bool> busy_{false};
    bool linkUp_ = false;
};

}  // namespace wltcl::ui
