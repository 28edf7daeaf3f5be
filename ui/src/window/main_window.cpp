#include "wltcl/ui/window/main_window.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/ui/view/cloud_view.h"

namespace wltcl::ui {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), view_(new CloudView(this)), cloud_(new core::Cloud) {
    setWindowTitle(tr("WLTCL truck compartment localisation"));
    setCentralWidget(view_);
    createActions();
    statusBar()->showMessage(tr("Ready. Open a cloud to view it."));
    resize(1280, 800);
}

void MainWindow::createActions() {
    openAction_ = new QAction(tr("&Open cloud..."), this);
    openAction_->setShortcut(QKeySequence::Open);
    openAction_->setToolTip(tr("Open a PCD or PLY point cloud"));
    connect(openAction_, &QAction::triggered, this, &MainWindow::chooseCloudFile);

    quitAction_ = new QAction(tr("&Quit"), this);
    quitAction_->setShortcut(QKeySequence::Quit);
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    aboutAction_ = new QAction(tr("&About WLTCL"), this);
    connect(aboutAction_, &QAction::triggered, this, &MainWindow::showAbout);

    QMenu* fileMenu = menuBar()->addMenu(tr("&File"));
    fileMenu->addAction(openAction_);
    fileMenu->addSeparator();
    fileMenu->addAction(quitAction_);
    QMenu* helpMenu = menuBar()->addMenu(tr("&Help"));
    helpMenu->addAction(aboutAction_);

    QToolBar* toolBar = addToolBar(tr("Main"));
    toolBar->setObjectName(QStringLiteral("mainToolBar"));
    toolBar->addAction(openAction_);
}

void MainWindow::chooseCloudFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open cloud"), QString(),
                                                      tr("Point clouds (*.pcd *.ply)"));
    if (!path.isEmpty()) openCloudFile(path);
}

bool MainWindow::openCloudFile(const QString& path) {
    try {
        auto loaded = core::loadCloud(path.toStdString());
        cloud_ = loaded.cloud;
    } catch (const core::InputError& error) {
        reportError(tr("Cannot open cloud"), QString::fromStdString(error.what()));
        return false;
    }
    view_->showCloud(*cloud_);
    statusBar()->showMessage(tr("%1: %n points", nullptr, static_cast<int>(cloud_->size()))
                                 .arg(path));
    emit cloudLoaded(static_cast<int>(cloud_->size()));
    return true;
}

void MainWindow::reportError(const QString& title, const QString& message) {
    lastError_ = message;
    statusBar()->showMessage(message);
    // Headless runs have nobody to click a dialog away; the status bar carries the message.
    if (QGuiApplication::platformName() != QLatin1String("offscreen"))
        QMessageBox::warning(this, title, message);
}

void MainWindow::showAbout() {
    QMessageBox::about(this, tr("About WLTCL"),
                       tr("WLTCL %1\nLocates fenced truck compartments with a rotating 2-D LiDAR.")
                           .arg(QApplication::applicationVersion()));
}

}  // namespace wltcl::ui
