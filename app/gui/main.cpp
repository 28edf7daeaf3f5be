// wltcl: the operator application.
#include <QApplication>
#include <QStandardPaths>
#include <QMessageBox>
#include <QCommandLineParser>
#include <QFile>
#include <QSettings>
#include <QTimer>

#include <cstdio>
#include <memory>
#include <optional>
#include <cstring>

#include "wltcl/hardware/common/termination_signals.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/view/vtk_bridge_widget.h"
#include "wltcl/ui/window/app_settings.h"
#include "wltcl/ui/window/guarded_application.h"
#include "wltcl/ui/window/language.h"
#include "wltcl/ui/window/main_window.h"
#include "wltcl/ui/window/single_instance.h"
#include "wltcl/ui/window/script_runner.h"

namespace {

// The Qt platform must be chosen before QApplication exists, so --offscreen is looked at in
// argv directly; QCommandLineParser documents it afterwards.
void selectOffscreenPlatformIfAsked(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--offscreen") == 0) qputenv("QT_QPA_PLATFORM", "offscreen");
}

int run(int argc, char** argv) {
    selectOffscreenPlatformIfAsked(argc, argv);
    wltcl::ui::VtkBridgeWidget::setDefaultSurfaceFormat();
    wltcl::ui::GuardedApplication application(argc, argv);
    QApplication::setApplicationName(QStringLiteral("wltcl"));
    QApplication::setOrganizationName(QStringLiteral("WLTCL"));
    QApplication::setApplicationVersion(QStringLiteral(WLTCL_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Locates fenced truck compartments with a rotating 2-D LiDAR."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption({QStringLiteral("offscreen"),
                      QStringLiteral("Run without a display (Qt offscreen platform).")});
    parser.addOption({QStringLiteral("screenshot"),
                      QStringLiteral("Save the 3-D view to <png> once shown, then quit."),
                      QStringLiteral("png")});
    parser.addOption({QStringLiteral("view"),
                      QStringLiteral("Camera preset: top, side, front or iso (default)."),
                      QStringLiteral("preset")});
    parser.addOption({QStringLiteral("lang"),
                      QStringLiteral("Language: en or zh_CN (default: the Settings choice, else en)."),
                      QStringLiteral("language")});
    parser.addOption({QStringLiteral("script"),
                      QStringLiteral("Run the commands of <file> (open, locate, save-result, save-csv, "
                                     "save-cloud, quit), then exit."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("locate"),
                      QStringLiteral("Locate the truck at once: scan with the devices, or in the opened cloud.")});
    parser.addOption({QStringLiteral("plc"),
                      QStringLiteral("Use the platform PLC at <address>[:port] (Modbus TCP, port 502)."),
                      QStringLiteral("address")});
    parser.addOption({QStringLiteral("lidar-port"), QStringLiteral("UDP port the LiDAR sends to (default 2368)."),
                      QStringLiteral("port")});
    parser.addOption({QStringLiteral("no-devices"), QStringLiteral("Run without devices (open clouds only).")});
    parser.addOption({QStringLiteral("site"), QStringLiteral("Site file of the loading bay (from the site set-up)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("simulated"),
                      QStringLiteral("Use the built-in simulated loading bay (PLC and LiDAR on loopback); the default "
                                     "until Settings name real devices.")});
    parser.addOption({QStringLiteral("seed"), QStringLiteral("Simulated bay: which truck is parked (default 1)."),
                      QStringLiteral("n")});
    parser.addOption({QStringLiteral("quit-after"),
                      QStringLiteral("Quit after <ms> milliseconds (smoke tests)."),
                      QStringLiteral("ms")});
    parser.addPositionalArgument(QStringLiteral("cloud"),
                                 QStringLiteral("A PCD or PLY cloud to open."), QStringLiteral("[cloud]"));
    parser.process(application);

    const QString language = parser.isSet(QStringLiteral("lang"))
                                 ? parser.value(QStringLiteral("lang"))
                                 : QSettings().value(QStringLiteral("language"), QStringLiteral("en")).toString();
    if (!wltcl::ui::installLanguage(application, language)) {
        std::fprintf(stderr, "wltcl: no translation for language '%s' (available: %s)\n", qPrintable(language),
                     qPrintable(wltcl::ui::availableLanguages().join(QStringLiteral(", "))));
        return 2;
    }

    // One operator window per PC; scripted and offscreen runs (CI, tests) do not claim it.
    std::unique_ptr<wltcl::ui::SingleInstance> instance;
    if (!parser.isSet(QStringLiteral("offscreen")) && !parser.isSet(QStringLiteral("script")) &&
        !parser.isSet(QStringLiteral("screenshot"))) {
        instance = std::make_unique<wltcl::ui::SingleInstance>(
            QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/wltcl.lock"));
        if (!instance->claimed()) {
            std::fprintf(stderr, "wltcl: %s\n", qPrintable(instance->problem()));
            QMessageBox::warning(nullptr, QStringLiteral("WLTCL"), instance->problem());
            return 1;
        }
    }

    wltcl::ui::MainWindow window;
    QObject::connect(&application, &wltcl::ui::GuardedApplication::eventFailed, &window,
                     &wltcl::ui::MainWindow::reportInternalError);
    window.show();
    // Stopped by a signal, the window closes as on Quit: a running sweep is cancelled, which sends
    // the platform STOP, instead of the platform finishing its move unattended.
    wltcl::hardware::quitOnTerminationSignals(application);
    int status = 0;
    // The saved settings, overridden by the command line for this run only.
    wltcl::ui::AppSettings settings = wltcl::ui::AppSettings::load(QSettings());
    if (parser.isSet(QStringLiteral("plc"))) {
        settings.devices = wltcl::ui::AppSettings::Devices::Real;
        settings.plcAddress = parser.value(QStringLiteral("plc"));
        if (!settings.plc()) {
            std::fprintf(stderr, "wltcl: --plc expects <IPv4 address>[:port], e.g. 192.168.0.10:502, not '%s'\n",
                         qPrintable(settings.plcAddress));
            return 2;
        }
    } else if (parser.isSet(QStringLiteral("simulated"))) {
        settings.devices = wltcl::ui::AppSettings::Devices::Simulated;
    } else if (parser.isSet(QStringLiteral("no-devices"))) {
        settings.devices = wltcl::ui::AppSettings::Devices::None;
    } else if (!parser.positionalArguments().isEmpty()) {
        settings.devices = wltcl::ui::AppSettings::Devices::None;  // a file to look at, not a bay to scan
    }
    if (parser.isSet(QStringLiteral("lidar-port"))) {
        bool portOk = false;
        const uint lidarPort = parser.value(QStringLiteral("lidar-port")).toUInt(&portOk);
        if (!portOk || lidarPort > 65535) {
            std::fprintf(stderr, "wltcl: --lidar-port expects 0..65535\n");
            return 2;
        }
        settings.lidarPort = static_cast<quint16>(lidarPort);
    }
    if (parser.isSet(QStringLiteral("seed"))) settings.simulatedSeed = parser.value(QStringLiteral("seed")).toULongLong();
    if (parser.isSet(QStringLiteral("site"))) settings.siteFile = parser.value(QStringLiteral("site"));
    if (settings.devices == wltcl::ui::AppSettings::Devices::Simulated && !parser.isSet(QStringLiteral("site")))
        settings.siteFile.clear();  // the simulated bay brings its own commissioned site
    if (!settings.problem().isEmpty()) {
        std::fprintf(stderr, "wltcl: settings: %s\n", qPrintable(settings.problem()));
        return 2;
    }
    if (!window.applySettings(settings)) status = 2;
    if (!parser.positionalArguments().isEmpty() &&
        !window.openCloudFile(parser.positionalArguments().constFirst()))
        status = 2;

    const QString view = parser.value(QStringLiteral("view"));
    using Preset = wltcl::ui::CloudView::CameraPreset;
    if (view == QLatin1String("top")) window.cloudView()->setCameraPreset(Preset::Top);
    if (view == QLatin1String("side")) window.cloudView()->setCameraPreset(Preset::Side);
    if (view == QLatin1String("front")) window.cloudView()->setCameraPreset(Preset::Front);

    std::unique_ptr<wltcl::ui::ScriptRunner> script;
    if (parser.isSet(QStringLiteral("script"))) {
        QFile file(parser.value(QStringLiteral("script")));
        if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
            std::fprintf(stderr, "wltcl: cannot read the script %s\n", qPrintable(file.fileName()));
            return 2;
        }
        script = std::make_unique<wltcl::ui::ScriptRunner>(window, QString::fromUtf8(file.readAll()).split(QLatin1Char('\n')));
        QObject::connect(script.get(), &wltcl::ui::ScriptRunner::finished, &application, [&script](int code) {
            if (code != 0) std::fprintf(stderr, "wltcl: %s\n", qPrintable(script->error()));
            QCoreApplication::exit(code);
        });
        script->start();
    }

    const bool locate = parser.isSet(QStringLiteral("locate")) && status == 0;
    if (locate) QTimer::singleShot(0, &window, &wltcl::ui::MainWindow::locateWhenReady);

    if (parser.isSet(QStringLiteral("screenshot"))) {
        const QString target = parser.value(QStringLiteral("screenshot"));
        auto shoot = [&window, target, &status] {
            const QImage frame = window.cloudView()->grabFrame();
            if (frame.isNull() || !frame.save(target)) {
                std::fprintf(stderr, "wltcl: cannot save a screenshot to %s (%s)\n",
                             qPrintable(target),
                             frame.isNull() ? "no OpenGL view" : "write failed");
                status = 2;
            }
            QApplication::quit();
        };
        // With --locate the picture waits for the result.
        if (locate)
            QObject::connect(&window, &wltcl::ui::MainWindow::locateFinished, &window,
                             [shoot] { QTimer::singleShot(300, shoot); });
        else
            QTimer::singleShot(300, &window, shoot);
    }
    if (parser.isSet(QStringLiteral("quit-after")))
        QTimer::singleShot(parser.value(QStringLiteral("quit-after")).toInt(), &application,
                           &QApplication::quit);
    if (status != 0 && !parser.isSet(QStringLiteral("screenshot"))) return status;
    const int exitCode = application.exec();
    return status != 0 ? status : exitCode;
}

}  // namespace

// Whatever escapes start-up or shut-down (the event loop has its own guard) ends the program
// with a message instead of an abort.
int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "wltcl: unexpected error: %s\n", error.what());
    } catch (...) {
        std::fprintf(stderr, "wltcl: unexpected error\n");
    }
    return 1;
}
