#include "wltcl/ui/window/script_runner.h"

#include <QEventLoop>
#include <QTimer>

#include <memory>

#include "wltcl/ui/window/main_window.h"
#include "wltcl/ui/window/calibration_wizard.h"
#include "wltcl/ui/window/device_session.h"
#include "wltcl/ui/window/settings_dialog.h"
#include "wltcl/ui/window/site_setup_dialog.h"
#include "wltcl/ui/window/result_dock.h"

namespace wltcl::ui {

ScriptRunner::ScriptRunner(MainWindow& window, QStringList lines, QObject* parent)
    : QObject(parent), window_(window), lines_(std::move(lines)) {
    connect(&window_, &MainWindow::locateFinished, this, [this] { QTimer::singleShot(0, this, &ScriptRunner::runNext); });
    connect(&window_, &MainWindow::scanFinished, this, [this](bool scanned) {
        if (!scanned) return fail(QStringLiteral("scan failed"));
        QTimer::singleShot(0, this, &ScriptRunner::runNext);
    });
}

void ScriptRunner::start() { QTimer::singleShot(0, this, &ScriptRunner::runNext); }

void ScriptRunner::fail(const QString& message) {
    error_ = QStringLiteral("script line %1: %2").arg(next_).arg(message);
    emit finished(2);
}

// "settings FILE", "site-setup FILE" or "calibration FILE": the dialog as the user sees it
// (for the user guide's pictures), closed again at once.
bool ScriptRunner::screenshotDialog(const QString& argument) {
    const QString which = argument.section(QLatin1Char(' '), 0, 0), file = argument.section(QLatin1Char(' '), 1).trimmed();
    std::unique_ptr<QDialog> dialog;
    if (which == QLatin1String("settings")) dialog = std::make_unique<SettingsDialog>(window_.settings(), &window_);
    else if (which == QLatin1String("site-setup"))
        dialog = std::make_unique<SiteSetupDialog>(window_.lastScene(), &window_, window_.devices()->link() ? window_.devices() : nullptr);
    else if (which == QLatin1String("calibration")) dialog = std::make_unique<CalibrationWizard>(window_.devices(), &window_);
    if (!dialog || file.isEmpty()) return false;
    dialog->show();
    QEventLoop rendering;  // let the 3-D views render
    QTimer::singleShot(500, &rendering, &QEventLoop::quit);
    rendering.exec();
    const bool saved = dialog->grab().save(file);
    dialog->close();
    return saved;
}

void ScriptRunner::runNext() {
    while (next_ < lines_.size()) {
        const QString line = lines_[next_++].trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#'))) continue;
        const QString command = line.section(QLatin1Char(' '), 0, 0);
        const QString argument = line.section(QLatin1Char(' '), 1).trimmed();
        if (command == QLatin1String("quit")) break;
        if (command == QLatin1String("locate")) {
            // After "open", the opened file is what the script wants located; otherwise a scan.
            if (opened_) {
                window_.locateInCloud();
                return;  // resumes on locateFinished
            }
            if (!window_.devices()->link()) return fail(QStringLiteral("locate needs an open cloud or devices (--simulated, --plc)"));
            window_.locateWhenReady();
            return;
        }
        if (command == QLatin1String("scan")) {
            if (!window_.devices()->link()) return fail(QStringLiteral("scan needs devices (--simulated, --plc)"));
            opened_ = false;
            window_.scanWhenReady();
            return;  // resumes on scanFinished
        }
        if (argument.isEmpty()) return fail(QStringLiteral("'%1' needs a file name").arg(command));
        bool ok = false;
        if (command == QLatin1String("open")) ok = opened_ = window_.openCloudFile(argument);
        else if (command == QLatin1String("save-result")) ok = window_.resultDock()->exportJson(argument);
        else if (command == QLatin1String("save-csv")) ok = window_.resultDock()->exportCsv(argument);
        else if (command == QLatin1String("save-cloud")) ok = window_.saveCloudFile(argument);
        else if (command == QLatin1String("screenshot")) ok = window_.grab().save(argument);
        else if (command == QLatin1String("screenshot-dialog")) ok = screenshotDialog(argument);
        else return fail(QStringLiteral("unknown command '%1'").arg(command));
        if (!ok) return fail(QStringLiteral("'%1' failed").arg(line));
    }
    emit finished(0);
}

}  // namespace wltcl::ui
