#pragma once

#include <QFutureWatcher>
#include <QMainWindow>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/hardware/plc/plc_client.h"
#include "wltcl/ui/window/app_settings.h"
#include "wltcl/ui/window/log_dock.h"

class QAction;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace wltcl::ui {

class CloudView;
class DeviceSession;
class DeviceStatusDock;
struct DeviceJobResult;
class HistoryDock;
class QtProgress;
class ResultDock;
class RunHistory;

// The operator's window: scan with the devices (or open a cloud), locate the truck off the GUI
// thread (progress and Cancel in the status bar), read the corners in the result dock, see them
// in the 3-D view. With devices and a site, Locate truck scans, locates and publishes in one press.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    CloudView* cloudView() const { return view_; }
    ResultDock* resultDock() const { return resultDock_; }
    HistoryDock* historyDock() const { return historyDock_; }
    DeviceStatusDock* deviceDock() const { return deviceDock_; }
    LogDock* logDock() const { return logDock_; }
    const core::Cloud& cloud() const { return *cloud_; }
    QAction* locateAction() const { return locateAction_; }
    QAction* scanAction() const { return scanAction_; }
    QAction* locateCloudAction() const { return locateCloudAction_; }
    QAction* settingsAction() const { return settingsAction_; }
    QAction* siteSetupAction() const { return siteSetupAction_; }
    QAction* calibrationAction() const { return calibrationAction_; }
    // The last scan in the platform frame (what the site set-up works on); may be empty.
    const core::Cloud& lastScene() const { return *lastScene_; }
    const AppSettings& settings() const { return settings_; }
    DeviceSession* devices() const { return devices_; }
    bool isLocating() const { return watcher_.isRunning(); }
    bool isBusy() const;

public slots:
    // Loads a PCD/PLY file into the view; returns false and tells the user why on failure.
    bool openCloudFile(const QString& path);
    // Writes the loaded cloud as binary PCD (x y z intensity).
    bool saveCloudFile(const QString& path);
    // With devices and a site: scan, locate and publish. Otherwise: locate in the loaded cloud.
    void locateTruck();
    // Always the loaded cloud (a file, or the last scan), never a new scan.
    void locateInCloud();
    // Devices, site, sweep and result destination as the settings say; false (and logged) when
    // a part could not be applied.
    bool applySettings(const AppSettings& settings);
    void showSettings();
    // The site set-up on the last scan (or a scene file opened in it); a saved site is used at once.
    void showSiteSetup();
    // The LiDAR calibration wizard; an accepted calibration is used for the next scans.
    void showCalibrationWizard();
    // One sweep with the devices; the scene appears in the view.
    void scan();
    // The same once the devices are up (the PLC link takes a moment after start-up), for
    // --locate and scripts; gives up with a message after 15 s.
    void locateWhenReady();
    void scanWhenReady();
    void cancelLocate();
    // Real devices: the PLC at `settings` (watched in the device dock) and the LiDAR on UDP
    // `lidarPort`.
    void connectPlc(const hardware::PlcClient::Settings& settings, quint16 lidarPort = 2368,
                    const QString& lidarAddress = {});
    // The simulated loading bay on loopback (PLC, LiDAR and a commissioned site).
    bool connectSimulatedDevices(std::uint64_t seed = 1);
    bool loadSiteFile(const QString& path);
    // An exception escaped a slot or an event handler (GuardedApplication): the action was
    // abandoned; the operator reads what was thrown, in the log and the status bar.
    void reportInternalError(const QString& what);

signals:
    void cloudLoaded(int pointCount);
    void locateFinished(bool located);
    void scanFinished(bool scanned);

private:
    struct LocateOutcome {
        std::optional<core::LocatorResult> result;
        QString error;  // bad input, or "cancelled"
    };

    void createActions();
    void createDocks();
    void chooseCloudFile();
    void chooseSaveFile();
    void createViewMenu();
    void createColouringActions(QMenu* viewMenu);
    void showAbout();
    void reportError(const QString& title, const QString& message);
    void log(const QString& message, LogDock::Level level = LogDock::Level::Info);
    void onLocateDone();
    void onDeviceJobDone(const DeviceJobResult& result);
    void whenDevicesReady(bool locate, const std::function<void()>& action);
    void showLocatorResult(const core::LocatorResult& result, const QString& cloudPath);
    QString keepScanCloud(const core::Cloud& cloud);
    void startProgress();
    void updateActionStates();

    CloudView* view_ = nullptr;
    ResultDock* resultDock_ = nullptr;
    HistoryDock* historyDock_ = nullptr;
    DeviceStatusDock* deviceDock_ = nullptr;
    DeviceSession* devices_ = nullptr;
    core::LocatorParameters locatorParameters_;  // from the settings' parameters file
    std::shared_ptr<RunHistory> history_;
    QString cloudPath_;
    LogDock* logDock_ = nullptr;
    QProgressBar* progressBar_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    core::Cloud::Ptr cloud_;
    QAction* openAction_ = nullptr;
    QAction* locateAction_ = nullptr;
    QAction* scanAction_ = nullptr;
    QAction* locateCloudAction_ = nullptr;
    QAction* settingsAction_ = nullptr;
    QAction* siteSetupAction_ = nullptr;
    QAction* calibrationAction_ = nullptr;
    QAction* historyAction_ = nullptr;
    core::Cloud::Ptr lastScene_{new core::Cloud};
    AppSettings settings_;
    QAction* saveAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* aboutAction_ = nullptr;
    QtProgress* progress_ = nullptr;
    QFutureWatcher<LocateOutcome> watcher_;
    QString lastError_;
};

}  // namespace wltcl::ui
