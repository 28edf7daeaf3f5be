#include "wltcl/ui/window/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QInputDialog>
#include <QApplication>
#include <QDateTime>
#include <QDir>
#include <QStandardPaths>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QToolBar>
#include <QtConcurrent/QtConcurrentRun>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/ui/history/history_dock.h"
#include "wltcl/ui/history/run_history.h"
#include "wltcl/ui/jobs/qt_progress.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/window/device_session.h"
#include "wltcl/ui/window/device_status_dock.h"
#include "wltcl/ui/window/log_dock.h"
#include "wltcl/ui/window/result_dock.h"

namespace wltcl::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), view_(new CloudView(this)), devices_(new DeviceSession(this)), cloud_(new core::Cloud),
      progress_(new QtProgress(this)) {
    setWindowTitle(tr("WLTCL truck compartment localisation"));
    setCentralWidget(view_);
    createActions();
    createDocks();
    progressBar_ = new QProgressBar(this);
    progressBar_->setRange(0, 100);
    progressBar_->setMaximumWidth(220);
    progressBar_->hide();
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->hide();
    statusBar()->addPermanentWidget(progressBar_);
    statusBar()->addPermanentWidget(cancelButton_);
    connect(cancelButton_, &QPushButton::clicked, this, &MainWindow::cancelLocate);
    connect(progress_, &QtProgress::progressed, this, [this](int percent, const QString& stage) {
        progressBar_->setValue(percent);
        progressBar_->setFormat(stage + QStringLiteral(" %p%"));
    });
    connect(&watcher_, &QFutureWatcher<LocateOutcome>::finished, this, &MainWindow::onLocateDone);
    connect(devices_, &DeviceSession::readinessChanged, this, &MainWindow::updateActionStates);
    connect(devices_, &DeviceSession::jobFinished, this,
            [this](const std::shared_ptr<const DeviceJobResult>& result) { onDeviceJobDone(*result); });
    connect(progress_, &QtProgress::progressed, this, [this](int percent, const QString&) {
        if (devices_->busy()) deviceDock_->showSweep(deviceDock_->sweepText(), percent);
    });
    connect(devices_, &DeviceSession::sweepStateChanged, this, [this](const QString& state, const QString& detail) {
        const QString names[][2] = {{QStringLiteral("homing"), tr("homing")},       {QStringLiteral("sweeping"), tr("sweeping")},
                                    {QStringLiteral("assembling"), tr("assembling")}, {QStringLiteral("done"), tr("done")},
                                    {QStringLiteral("fault"), tr("fault")},         {QStringLiteral("cancelled"), tr("cancelled")}};
        QString shown = state;
        for (const auto& name : names)
            if (name[0] == state) shown = name[1];
        deviceDock_->showSweep(shown, state == QLatin1String("done") ? 100 : state == QLatin1String("homing") ? 0 : -1);
        log(detail.isEmpty() ? tr("Sweep: %1").arg(state) : tr("Sweep: %1 (%2)").arg(state, detail));
    });
    statusBar()->showMessage(tr("Ready. Open a cloud to view it."));
    updateActionStates();
    resize(1280, 800);
}

MainWindow::~MainWindow() {
    // The workers read the cloud and report to progress_: let them stop before they go.
    progress_->cancel();
    watcher_.waitForFinished();
    delete devices_;  // joins the PLC worker and any scan on it
    devices_ = nullptr;
}

bool MainWindow::isBusy() const { return watcher_.isRunning() || devices_->busy(); }

void MainWindow::createActions() {
    openAction_ = new QAction(tr("&Open cloud..."), this);
    openAction_->setShortcut(QKeySequence::Open);
    openAction_->setToolTip(tr("Open a PCD or PLY point cloud"));
    connect(openAction_, &QAction::triggered, this, &MainWindow::chooseCloudFile);

    saveAction_ = new QAction(tr("&Save cloud..."), this);
    saveAction_->setShortcut(QKeySequence::Save);
    connect(saveAction_, &QAction::triggered, this, &MainWindow::chooseSaveFile);

    scanAction_ = new QAction(tr("S&can"), this);
    scanAction_->setShortcut(QKeySequence(Qt::Key_F6));
    connect(scanAction_, &QAction::triggered, this, &MainWindow::scan);

    locateAction_ = new QAction(tr("&Locate truck"), this);
    locateAction_->setShortcut(QKeySequence(Qt::Key_F5));
    connect(locateAction_, &QAction::triggered, this, &MainWindow::locateTruck);

    locateCloudAction_ = new QAction(tr("Locate in &opened cloud"), this);
    locateCloudAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    connect(locateCloudAction_, &QAction::triggered, this, &MainWindow::locateInCloud);

    siteSetupAction_ = new QAction(tr("Site set-&up..."), this);
    siteSetupAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    siteSetupAction_->setToolTip(tr("Pick the four reflective boards in a sweep of the empty bay and save the site file"));
    connect(siteSetupAction_, &QAction::triggered, this, &MainWindow::showSiteSetup);

    calibrationAction_ = new QAction(tr("&Calibration wizard..."), this);
    calibrationAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    calibrationAction_->setToolTip(tr("Calibrate the LiDAR's mounting on the platform from sweeps of boards"));
    connect(calibrationAction_, &QAction::triggered, this, &MainWindow::showCalibrationWizard);

    historyAction_ = new QAction(tr("&History"), this);
    historyAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_H));
    historyAction_->setToolTip(tr("Show the runs of this station (Ctrl+H)"));
    connect(historyAction_, &QAction::triggered, this, [this] {
        historyDock_->show();
        historyDock_->raise();
        historyDock_->refresh();
    });

    settingsAction_ = new QAction(tr("S&ettings..."), this);
    settingsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
    settingsAction_->setToolTip(tr("Devices, site file, sweep, result destination, language"));
    connect(settingsAction_, &QAction::triggered, this, &MainWindow::showSettings);

    quitAction_ = new QAction(tr("&Quit"), this);
    quitAction_->setShortcut(QKeySequence::Quit);
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    aboutAction_ = new QAction(tr("&About WLTCL"), this);
    connect(aboutAction_, &QAction::triggered, this, &MainWindow::showAbout);

    QMenu* fileMenu = menuBar()->addMenu(tr("&File"));
    fileMenu->addAction(openAction_);
    fileMenu->addAction(saveAction_);
    fileMenu->addSeparator();
    fileMenu->addAction(settingsAction_);
    fileMenu->addSeparator();
    fileMenu->addAction(quitAction_);
    createViewMenu();
    QMenu* truckMenu = menuBar()->addMenu(tr("&Truck"));
    truckMenu->addAction(scanAction_);
    truckMenu->addAction(locateAction_);
    truckMenu->addAction(locateCloudAction_);
    truckMenu->addSeparator();
    truckMenu->addAction(historyAction_);
    QMenu* siteMenu = menuBar()->addMenu(tr("S&ite"));
    siteMenu->addAction(siteSetupAction_);
    siteMenu->addAction(calibrationAction_);
    QMenu* helpMenu = menuBar()->addMenu(tr("&Help"));
    helpMenu->addAction(aboutAction_);

    QToolBar* toolBar = addToolBar(tr("Main"));
    toolBar->setObjectName(QStringLiteral("mainToolBar"));
    toolBar->addAction(openAction_);
    toolBar->addAction(scanAction_);
    toolBar->addAction(locateAction_);
}

void MainWindow::createViewMenu() {
    QMenu* viewMenu = menuBar()->addMenu(tr("&View"));
    using Preset = CloudView::CameraPreset;
    const struct {
        const char* text;
        Preset preset;
        Qt::Key key;
    } presets[] = {{QT_TR_NOOP("&Top"), Preset::Top, Qt::Key_1},
                   {QT_TR_NOOP("&Side"), Preset::Side, Qt::Key_2},
                   {QT_TR_NOOP("&Front"), Preset::Front, Qt::Key_3},
                   {QT_TR_NOOP("&Isometric"), Preset::Iso, Qt::Key_4}};
    for (const auto& p : presets) {
        QAction* action = viewMenu->addAction(tr(p.text));
        action->setShortcut(QKeySequence(Qt::CTRL | p.key));
        const Preset preset = p.preset;
        connect(action, &QAction::triggered, this, [this, preset] { view_->setCameraPreset(preset); });
    }
    viewMenu->addSeparator();
    QAction* reset = viewMenu->addAction(tr("&Reset camera"));
    reset->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    connect(reset, &QAction::triggered, view_, &CloudView::resetCamera);
    QAction* larger = viewMenu->addAction(tr("&Larger points"));
    larger->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Plus));
    connect(larger, &QAction::triggered, this, [this] { view_->setPointSize(view_->pointSize() + 1.0f); });
    QAction* smaller = viewMenu->addAction(tr("S&maller points"));
    smaller->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Minus));
    connect(smaller, &QAction::triggered, this, [this] { view_->setPointSize(view_->pointSize() - 1.0f); });
    viewMenu->addSeparator();
    createColouringActions(viewMenu);
}

void MainWindow::createColouringActions(QMenu* viewMenu) {
    using Mode = CloudColouring::Mode;
    auto* group = new QActionGroup(this);
    const struct {
        const char* text;
        Mode mode;
    } modes[] = {{QT_TR_NOOP("Colour by &height"), Mode::Height},
                 {QT_TR_NOOP("Colour by &intensity"), Mode::Intensity},
                 {QT_TR_NOOP("Colour by &plane"), Mode::Plane}};
    for (const auto& m : modes) {
        QAction* action = viewMenu->addAction(tr(m.text));
        action->setCheckable(true);
        action->setChecked(m.mode == Mode::Height);
        group->addAction(action);
        const Mode mode = m.mode;
        connect(action, &QAction::triggered, this, [this, mode] {
            CloudColouring colouring = view_->colouring();
            colouring.mode = mode;
            view_->setColouring(colouring);
        });
    }
    QAction* automatic = viewMenu->addAction(tr("&Automatic intensity range"));
    automatic->setCheckable(true);
    automatic->setChecked(true);
    connect(automatic, &QAction::toggled, this, [this](bool on) {
        CloudColouring colouring = view_->colouring();
        colouring.automaticRange = on;
        view_->setColouring(colouring);
    });
    QAction* fixed = viewMenu->addAction(tr("&Fixed intensity range..."));
    connect(fixed, &QAction::triggered, this, [this, automatic] {
        CloudColouring colouring = view_->colouring();
        bool ok = false;
        const int low = QInputDialog::getInt(this, tr("Fixed intensity range"), tr("Lowest RSSI"), static_cast<int>(colouring.low), 0, 254, 1, &ok);
        if (!ok) return;
        const int high = QInputDialog::getInt(this, tr("Fixed intensity range"), tr("Highest RSSI"), std::max(low + 1, static_cast<int>(colouring.high)),
                                              low + 1, 255, 1, &ok);
        if (!ok) return;
        colouring.low = low;
        colouring.high = high;
        colouring.automaticRange = false;
        automatic->setChecked(false);
        view_->setColouring(colouring);
    });
}

void MainWindow::createDocks() {
    resultDock_ = new ResultDock(this);
    addDockWidget(Qt::RightDockWidgetArea, resultDock_);
    // The data directory of docs/user-guide.md: history, sites and calibrations live there.
    const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(data);
    history_ = std::make_shared<RunHistory>(data + QStringLiteral("/history.sqlite"));
    historyDock_ = new HistoryDock(history_, this);
    addDockWidget(Qt::RightDockWidgetArea, historyDock_);
    connect(historyDock_, &HistoryDock::openCloudRequested, this, &MainWindow::openCloudFile);
    if (!history_->isOpen()) QMetaObject::invokeMethod(this, [this] { log(history_->errorString()); }, Qt::QueuedConnection);
    logDock_ = new LogDock(this);
    addDockWidget(Qt::BottomDockWidgetArea, logDock_);
    deviceDock_ = new DeviceStatusDock(this);
    addDockWidget(Qt::RightDockWidgetArea, deviceDock_);
}

void MainWindow::updateActionStates() {
    const bool running = isBusy();
    const bool hasCloud = !cloud_->empty();
    const QString scanProblem = devices_->notReadyReason(false), deviceLocateProblem = devices_->notReadyReason(true);
    scanAction_->setEnabled(!running && scanProblem.isEmpty());
    scanAction_->setToolTip(running ? tr("A job is running") : scanProblem.isEmpty() ? tr("Sweep the platform and show the scene (F6)") : scanProblem);
    const bool withDevices = deviceLocateProblem.isEmpty();
    locateAction_->setEnabled(!running && (withDevices || hasCloud));
    locateAction_->setToolTip(running       ? tr("A job is running")
                              : withDevices ? tr("Scan, find the compartment's 8 corners and send them to the robot (F5)")
                              : hasCloud    ? tr("Find the compartment's 8 corners in the loaded cloud (F5)")
                                            : tr("Open a vehicle cloud, or connect devices with a site: %1").arg(deviceLocateProblem));
    locateCloudAction_->setEnabled(!running && hasCloud);
    locateCloudAction_->setToolTip(hasCloud ? tr("Find the corners in the cloud on screen, without a new scan (Ctrl+L)")
                                            : tr("Open or scan a cloud first"));
    settingsAction_->setEnabled(!running);
    siteSetupAction_->setEnabled(!running);
    calibrationAction_->setEnabled(!running);
    openAction_->setEnabled(!running);
    saveAction_->setEnabled(hasCloud);
    saveAction_->setToolTip(hasCloud ? tr("Save the loaded cloud as PCD") : tr("Open or scan a cloud first"));
}

void MainWindow::log(const QString& message, LogDock::Level level) { logDock_->add(message, level); }

void MainWindow::chooseCloudFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open cloud"), QString(),
                                                      tr("Point clouds (*.pcd *.ply)"));
    if (!path.isEmpty()) openCloudFile(path);
}

void MainWindow::chooseSaveFile() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save cloud"), QString(), tr("PCD (*.pcd)"));
    if (!path.isEmpty()) saveCloudFile(path);
}

bool MainWindow::saveCloudFile(const QString& path) {
    try {
        core::saveCloud(*cloud_, path.toStdString());
    } catch (const core::InputError& error) {
        reportError(tr("Cannot save cloud"), QString::fromStdString(error.what()));
        return false;
    }
    log(tr("Saved %1").arg(path));
    return true;
}

bool MainWindow::openCloudFile(const QString& path) {
    if (watcher_.isRunning()) return false;
    try {
        auto loaded = core::loadCloud(path.toStdString());
        cloud_ = loaded.cloud;
    } catch (const core::InputError& error) {
        reportError(tr("Cannot open cloud"), QString::fromStdString(error.what()));
        return false;
    }
    view_->showCloud(*cloud_);
    resultDock_->clear();
    cloudPath_ = path;
    const QString message = tr("%1: %n points", nullptr, static_cast<int>(cloud_->size())).arg(path);
    statusBar()->showMessage(message);
    log(message);
    updateActionStates();
    emit cloudLoaded(static_cast<int>(cloud_->size()));
    return true;
}

void MainWindow::startProgress() {
    progress_->reset();
    progressBar_->setValue(0);
    progressBar_->show();
    cancelButton_->show();
}

void MainWindow::locateTruck() {
    if (isBusy()) return;
    if (devices_->notReadyReason(true).isEmpty()) {
        startProgress();
        log(tr("Locate truck: scanning with %1").arg(devices_->description()));
        devices_->start(true, progress_);
        updateActionStates();
        return;
    }
    locateInCloud();
}

void MainWindow::locateInCloud() {
    if (isBusy() || cloud_->empty()) return;
    startProgress();
    log(tr("Locating the compartment in %n points", nullptr, static_cast<int>(cloud_->size())));
    const core::Cloud::ConstPtr cloud = cloud_;
    QtProgress* progress = progress_;
    const core::LocatorParameters parameters = locatorParameters_;
    watcher_.setFuture(QtConcurrent::run([cloud, progress, parameters]() {
        LocateOutcome outcome;
        try {
            outcome.result = core::CompartmentLocator(parameters).locate(*cloud, *progress);
        } catch (const core::Cancelled&) {
            outcome.error = QStringLiteral("cancelled");
        } catch (const core::InputError& error) {
            outcome.error = QString::fromStdString(error.what());
        }
        return outcome;
    }));
    updateActionStates();
}

void MainWindow::cancelLocate() {
    if (!isBusy()) return;
    progress_->cancel();
    log(tr("Cancel requested"));
}

void MainWindow::onLocateDone() {
    progressBar_->hide();
    cancelButton_->hide();
    const LocateOutcome outcome = watcher_.result();
    updateActionStates();
    if (!outcome.result) {
        const QString message = outcome.error == QLatin1String("cancelled") ? tr("Locate cancelled") : outcome.error;
        statusBar()->showMessage(message);
        log(message);
        if (outcome.error != QLatin1String("cancelled")) reportError(tr("Cannot locate"), message);
        emit locateFinished(false);
        return;
    }
    showLocatorResult(*outcome.result, cloudPath_);
    emit locateFinished(outcome.result->located());
}

void MainWindow::showLocatorResult(const core::LocatorResult& result, const QString& cloudPath) {
    // Which site and calibration the run used, so a later look at the history can tell.
    const auto& site = devices_->site();
    const QString siteName = site ? (settings_.siteFile.isEmpty() ? devices_->description() : settings_.siteFile) : QString();
    const QString calibration = site ? QString::fromStdString(site->calibrationId) : QString();
    if (!history_->record(result, cloudPath, siteName, calibration)) log(tr("History: %1").arg(history_->errorString()), LogDock::Level::Warning);
    historyDock_->refresh();
    resultDock_->showResult(result);
    view_->showResult(result);
    const QString message =
        result.located()    ? tr("Located in %1 ms").arg(result.timingMs.at("total"), 0, 'f', 0)
        : result.uncertain() ? tr("Uncertain, not sent to the robot: %1").arg(QString::fromStdString(result.reason))
                             : tr("No compartment found: %1").arg(QString::fromStdString(result.reason));
    statusBar()->showMessage(message);
    log(message, result.located() ? LogDock::Level::Info : LogDock::Level::Warning);
}

void MainWindow::reportError(const QString& title, const QString& message) {
    lastError_ = message;
    statusBar()->showMessage(message);
    log(title + QStringLiteral(": ") + message, LogDock::Level::Error);
    // Headless runs have nobody to click a dialog away; the status bar carries the message.
    if (QGuiApplication::platformName() != QLatin1String("offscreen"))
        QMessageBox::warning(this, title, message);
}

void MainWindow::reportInternalError(const QString& what) {
    reportError(tr("Internal error"),
                tr("%1. The action was abandoned; a running sweep goes on and can be cancelled. Please report this.")
                    .arg(what));
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About WLTCL"),
                       tr("WLTCL %1\nLocates fenced truck compartments with a rotating 2-D LiDAR.")
                           .arg(QApplication::applicationVersion()));
}

}  // namespace wltcl::ui
