#pragma once

#include <QFutureWatcher>
#include <QMainWindow>
#include <QString>

#include <memory>
#include <optional>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/hardware/plc/plc_client.h"

class QAction;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;

namespace wltcl::hardware {
class PlcEmulator;
class PlcLink;
}  // namespace wltcl::hardware

namespace wltcl::ui {

class CloudView;
class DeviceStatusDock;
class HistoryDock;
class QtProgress;
class ResultDock;
class RunHistory;

// The operator's window: open a cloud, locate the truck in it off the GUI thread (progress and
// Cancel in the status bar), read the corners in the result dock, see them in the 3-D view.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    CloudView* cloudView() const { return view_; }
    ResultDock* resultDock() const { return resultDock_; }
    HistoryDock* historyDock() const { return historyDock_; }
    DeviceStatusDock* deviceDock() const { return deviceDock_; }
    const core::Cloud& cloud() const { return *cloud_; }
    QAction* locateAction() const { return locateAction_; }
    bool isLocating() const { return watcher_.isRunning(); }

public slots:
    // Loads a PCD/PLY file into the view; returns false and tells the user why on failure.
    bool openCloudFile(const QString& path);
    // Writes the loaded cloud as binary PCD (x y z intensity).
    bool saveCloudFile(const QString& path);
    // Locates the compartment in the loaded cloud on a worker thread.
    void locateTruck();
    void cancelLocate();
    // Watches the PLC at `settings` in the device dock; the link runs on its own thread.
    void connectPlc(const hardware::PlcClient::Settings& settings);
    // Starts the built-in simulated PLC on loopback and watches it; false if it cannot listen.
    bool connectSimulatedPlc();

signals:
    void cloudLoaded(int pointCount);
    void locateFinished(bool located);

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
    void showAbout();
    void reportError(const QString& title, const QString& message);
    void log(const QString& message);
    void onLocateDone();
    void updateActionStates();

    CloudView* view_ = nullptr;
    ResultDock* resultDock_ = nullptr;
    HistoryDock* historyDock_ = nullptr;
    DeviceStatusDock* deviceDock_ = nullptr;
    std::unique_ptr<hardware::PlcEmulator> simulatedPlc_;  // declared before the link: it outlives it
    std::unique_ptr<hardware::PlcLink> plcLink_;
    std::shared_ptr<RunHistory> history_;
    QString cloudPath_;
    QPlainTextEdit* logView_ = nullptr;
    QProgressBar* progressBar_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    core::Cloud::Ptr cloud_;
    QAction* openAction_ = nullptr;
    QAction* locateAction_ = nullptr;
    QAction* saveAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* aboutAction_ = nullptr;
    QtProgress* progress_ = nullptr;
    QFutureWatcher<LocateOutcome> watcher_;
    QString lastError_;
};

}  // namespace wltcl::ui
