// Settings: the dialog refuses values that cannot work and says why; settings persist; the
// window follows them (devices, result destination).
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QRadioButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <modbus.h>

#include "wltcl/ui/window/app_settings.h"
#include "wltcl/ui/window/device_session.h"
#include "wltcl/ui/window/main_window.h"
#include "wltcl/ui/window/result_dock.h"

#include <QTableWidget>
#include "wltcl/ui/window/settings_dialog.h"

using wltcl::ui::AppSettings;

class SettingsTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aBadPlcAddressKeepsOkDisabledAndSaysWhy() {
        wltcl::ui::SettingsDialog dialog(AppSettings{});
        QVERIFY(dialog.acceptable());
        dialog.realDevicesButton()->setChecked(true);
        dialog.plcAddressEdit()->setText(QStringLiteral("plc.local"));
        QVERIFY(!dialog.acceptable());
        QVERIFY(dialog.problemText().contains(QStringLiteral("IPv4")));
        dialog.plcAddressEdit()->setText(QStringLiteral("10.0.0.7:1502"));
        QVERIFY(dialog.acceptable());
        QCOMPARE(dialog.settings().devices, AppSettings::Devices::Real);
        QCOMPARE(dialog.settings().plc()->port, 1502);
    }

    void aSweepThatEndsBeforeItStartsIsRefused() {
        wltcl::ui::SettingsDialog dialog(AppSettings{});
        dialog.sweepEndEdit()->setValue(-1.0);
        QVERIFY(!dialog.acceptable());
        QVERIFY(dialog.problemText().contains(QStringLiteral("sweep")));
    }

    // "Fast" versus "fine" is the trade-off of a shift supervisor counting trucks per hour; the
    // dialog offers the three ways and a hand-edited settings file with another word is refused.
    void theLocateSweepDensityIsChosenInTheDialogAndChecked() {
        AppSettings settings;
        settings.sweepDensity = QStringLiteral("fast");
        wltcl::ui::SettingsDialog dialog(settings);
        QCOMPARE(dialog.settings().sweepDensity, QStringLiteral("fast"));
        auto* combo = dialog.findChild<QComboBox*>(QStringLiteral("sweepDensity"));
        QVERIFY(combo);
        QCOMPARE(combo->count(), 3);
        combo->setCurrentIndex(combo->findData(QStringLiteral("fixed")));
        QCOMPARE(dialog.settings().sweepDensity, QStringLiteral("fixed"));
        settings.sweepDensity = QStringLiteral("quick");
        QVERIFY(settings.problem().contains(QStringLiteral("'quick'")));
    }

    void aParametersFileIsCheckedAndUsed() {
        QTemporaryDir folder;
        const QString bad = folder.filePath(QStringLiteral("bad.json")), good = folder.filePath(QStringLiteral("good.json"));
        {
            QFile file(bad);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(R"({"confidence_threshold": 2})");
        }
        {
            QFile file(good);
            QVERIFY(file.open(QIODevice::WriteOnly));
            file.write(R"({"cab_direction": "+x"})");
        }
        AppSettings settings;
        settings.parametersFile = bad;
        QVERIFY(settings.problem().contains(QStringLiteral("confidence_threshold")));
        QVERIFY(settings.problem().contains(bad));
        settings.parametersFile = good;
        QVERIFY(settings.problem().isEmpty());
        QCOMPARE(settings.locatorParameters().cabDirection, wltcl::core::CabDirection::PlusX);
        wltcl::ui::SettingsDialog dialog(settings);
        QCOMPARE(dialog.settings().parametersFile, good);
    }

    void settingsSurviveARestart() {
        QTemporaryDir folder;
        const QString file = folder.filePath(QStringLiteral("wltcl.ini"));
        AppSettings chosen;
        chosen.devices = AppSettings::Devices::Real;
        chosen.plcAddress = QStringLiteral("192.168.5.20:502");
        chosen.siteFile = QStringLiteral("/srv/bay3/site.json");
        chosen.parametersFile = QStringLiteral("/srv/bay3/locator.json");
        chosen.sweepSpeedDegreesPerSecond = 10.0;
        chosen.sweepDensity = QStringLiteral("fast");
        chosen.resultTarget = AppSettings::ResultTarget::OwnServer;
        chosen.language = QStringLiteral("zh_CN");
        chosen.metres = true;
        chosen.lidarAddress = QStringLiteral("192.168.198.2");
        chosen.scansKept = 50;
        {
            QSettings store(file, QSettings::IniFormat);
            chosen.save(store);
        }
        const AppSettings loaded = AppSettings::load(QSettings(file, QSettings::IniFormat));
        QCOMPARE(loaded.devices, AppSettings::Devices::Real);
        QCOMPARE(loaded.plcAddress, chosen.plcAddress);
        QCOMPARE(loaded.siteFile, chosen.siteFile);
        QCOMPARE(loaded.parametersFile, chosen.parametersFile);
        QCOMPARE(loaded.sweepSpeedDegreesPerSecond, 10.0);
        QCOMPARE(loaded.sweepDensity, QStringLiteral("fast"));
        QCOMPARE(loaded.resultTarget, AppSettings::ResultTarget::OwnServer);
        QCOMPARE(loaded.language, QStringLiteral("zh_CN"));
        QVERIFY(loaded.metres);
        QCOMPARE(loaded.lidarAddress, chosen.lidarAddress);
        QCOMPARE(loaded.scansKept, 50);
    }

    // Only the sensor's address feeds a sweep; a name or a typo is refused before it is used,
    // and what the dialog does not show (the scans kept, the calibration file) survives it.
    void theLidarAddressIsCheckedAndHiddenSettingsSurviveTheDialog() {
        AppSettings start;
        start.scansKept = 7;
        start.calibrationFile = QStringLiteral("/srv/bay3/calibration.json");
        wltcl::ui::SettingsDialog dialog(start);
        dialog.realDevicesButton()->setChecked(true);
        AppSettings wrong = dialog.settings();
        wrong.lidarAddress = QStringLiteral("lidar.local");
        QVERIFY(wrong.problem().contains(QStringLiteral("LiDAR address")));
        wrong.lidarAddress = QStringLiteral("192.168.198.2");
        QVERIFY(wrong.problem().isEmpty());
        QCOMPARE(dialog.settings().scansKept, 7);
        QCOMPARE(dialog.settings().calibrationFile, start.calibrationFile);
    }

    void cornersCanBeShownInMetres() {
        wltcl::ui::MainWindow window;
        AppSettings settings;
        settings.devices = AppSettings::Devices::None;
        settings.metres = true;
        QVERIFY(window.applySettings(settings));
        QCOMPARE(window.resultDock()->cornerTable()->horizontalHeaderItem(1)->text(), QStringLiteral("x (m)"));
        settings.metres = false;
        QVERIFY(window.applySettings(settings));
        QCOMPARE(window.resultDock()->cornerTable()->horizontalHeaderItem(1)->text(), QStringLiteral("x (mm)"));
    }

    void withoutDevicesOnlyOpenedCloudsCanBeLocated() {
        wltcl::ui::MainWindow window;
        AppSettings none;
        none.devices = AppSettings::Devices::None;
        QVERIFY(window.applySettings(none));
        QVERIFY(!window.scanAction()->isEnabled());
        QVERIFY(!window.devices()->link());
    }

    void resultsCanBeServedOnOurOwnModbusServer() {
        wltcl::ui::MainWindow window;
        AppSettings settings;
        settings.simulatedSeed = 8;
        settings.resultTarget = AppSettings::ResultTarget::OwnServer;
        settings.resultServerPort = 0;  // a free port
        QVERIFY(window.applySettings(settings));
        const int port = window.devices()->resultServerPort();
        QVERIFY(port > 0);
        QTRY_VERIFY_WITH_TIMEOUT(window.locateAction()->isEnabled(), 15000);
        QSignalSpy finished(&window, &wltcl::ui::MainWindow::locateFinished);
        window.locateAction()->trigger();
        QVERIFY(finished.wait(60000));
        const bool located = finished.at(0).at(0).toBool();
        // The robot polls our server: RESULT_STATUS (register 101) is 1 for a located truck, and
        // a failure's own status otherwise (a loaded machine may thin the quick sweep too much).
        modbus_t* robot = modbus_new_tcp("127.0.0.1", port);
        QVERIFY(robot);
        QCOMPARE(modbus_connect(robot), 0);
        uint16_t registers[2] = {0, 0};
        QCOMPARE(modbus_read_registers(robot, 100, 2, registers), 2);
        modbus_close(robot);
        modbus_free(robot);
        QVERIFY(registers[0] > 0);
        if (located) QCOMPARE(registers[1], uint16_t{1});
        else QVERIFY(registers[1] != 1);
    }
};

QTEST_MAIN(SettingsTest)
#include "settings_test.moc"
