// The shift operator's path with devices: on the simulated loading bay (PLC over Modbus TCP, LiDAR
// over UDP, on loopback), Locate truck scans, locates and fills the result dock; Scan shows the
// scene; Cancel stops a running sweep; without devices or a site the actions say why not.
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QtTest>

#include "wltcl/hardware/plc/plc_client.h"
#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/publishing/result_block.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/ui/history/history_dock.h"
#include "wltcl/ui/jobs/qt_progress.h"
#include "wltcl/ui/window/calibration_wizard.h"
#include "wltcl/ui/window/device_session.h"
#include "wltcl/ui/window/device_status_dock.h"
#include "wltcl/ui/window/main_window.h"
#include "wltcl/ui/window/result_dock.h"

using wltcl::ui::MainWindow;

class DeviceScanTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void withoutDevicesScanIsDisabledAndSaysWhy() {
        MainWindow window;
        QVERIFY(!window.scanAction()->isEnabled());
        QVERIFY(window.scanAction()->toolTip().contains(QStringLiteral("No devices connected")));
        QVERIFY(!window.locateAction()->isEnabled());
    }

    void locateTruckOnTheSimulatedBayFillsTheResultDock() {
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(3));
        QTRY_VERIFY_WITH_TIMEOUT(window.locateAction()->isEnabled(), 15000);
        QVERIFY(window.locateAction()->toolTip().contains(QStringLiteral("send them to the robot")));
        QSignalSpy finished(&window, &MainWindow::locateFinished);
        const int historyBefore = window.historyDock()->table()->rowCount();
        window.locateAction()->trigger();
        QVERIFY(!window.locateAction()->isEnabled());  // one job at a time
        // The platform angle moves on the dock while the sweep runs.
        QTRY_VERIFY_WITH_TIMEOUT(window.deviceDock()->stateText() == QStringLiteral("Sweeping"), 15000);
        QVERIFY(!window.scanAction()->isEnabled());
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        QCOMPARE(window.resultDock()->cornerTable()->rowCount(), 8);
        QVERIFY(window.resultDock()->statusText().contains(QStringLiteral("ocated")));
        // The sweep came from the site, and the log says so with the time it took.
        QVERIFY2(window.logDock()->shownText().contains(QStringLiteral("the angles that see the parking area")),
                 qPrintable(window.logDock()->shownText()));
        QVERIFY(window.cloud().size() > 5000);  // the vehicle cloud is shown
        QCOMPARE(window.historyDock()->table()->rowCount(), historyBefore + 1);
        QVERIFY(window.locateAction()->isEnabled());
        // The device dock tells the LiDAR is streaming, the PLC answering, and the sweep finished.
        auto* dock = window.deviceDock();
        QTRY_VERIFY_WITH_TIMEOUT(dock->lidarText().contains(QStringLiteral("packets/s")), 5000);
        const double rate = dock->lidarText().section(QLatin1Char(' '), 0, 0).toDouble();  // 187.5 packets/s, give or take a timer tick
        QVERIFY2(rate > 100 && rate < 300, qPrintable(dock->lidarText()));
        QTRY_VERIFY_WITH_TIMEOUT(dock->heartbeatText().endsWith(QStringLiteral("ms ago")), 5000);
        // Statuses kept coming while the sweep ran as a job, so the age stays short.
        QVERIFY2(dock->heartbeatText().section(QLatin1Char(' '), 0, 0).toInt() < 2000, qPrintable(dock->heartbeatText()));
        QCOMPARE(dock->sweepText(), QStringLiteral("done"));
        QCOMPARE(dock->faultText(), QStringLiteral("none"));
    }

    // The robot reads block R of the PLC: once the platform moves for anything else than a
    // Locate truck, the corners there belong to a truck that may have left.
    void aPlainScanAndACalibrationSweepLeaveNoEarlierCornersInThePlcBlock() {
        using wltcl::hardware::ResultStatus;
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(3));
        auto& plc = window.devices()->simulatedDevices()->plc();
        const auto status = [&plc] { return static_cast<ResultStatus>(plc.resultBlock()[1]); };
        const auto locate = [&] {
            QTRY_VERIFY_WITH_TIMEOUT(window.locateAction()->isEnabled(), 15000);
            QSignalSpy located(&window, &MainWindow::locateFinished);
            window.locateAction()->trigger();
            QVERIFY(located.wait(60000));
            QCOMPARE(status(), ResultStatus::Ok);
        };
        locate();
        QSignalSpy scanned(&window, &MainWindow::scanFinished);
        window.scanAction()->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(window.deviceDock()->sweepText(), QStringLiteral("sweeping"), 15000);
        QCOMPARE(status(), ResultStatus::None);
        QVERIFY(scanned.wait(60000));
        QCOMPARE(status(), ResultStatus::None);

        locate();
        wltcl::ui::CalibrationWizard wizard(window.devices());
        QSignalSpy recorded(window.devices(), &wltcl::ui::DeviceSession::sweepRecorded);
        QVERIFY(wizard.recordSweep());
        QTRY_COMPARE_WITH_TIMEOUT(status(), ResultStatus::None, 15000);
        QVERIFY(recorded.wait(60000));
        QCOMPARE(status(), ResultStatus::None);
    }

    // After a reconnect (a pulled cable, a restarted PLC) block R may hold a truck that left
    // while the PC was away: the link's first job invalidates it.
    // The program restarted (a crash, a power cut, a new shift) while block R still holds the last
    // truck's corners under status Ok: the robot must not load by them once more.
    void atStartUpTheBlockLeftByAnEarlierRunIsSetToNoResult() {
        using namespace wltcl::hardware;
        PlcEmulator plc;
        QVERIFY(plc.start());
        PlcClient::Settings settings;
        settings.port = plc.port();
        {
            PlcClient earlierRun(settings);
            QVERIFY(earlierRun.connect());
            ResultBlock block{};
            block[0] = 41;
            block[1] = static_cast<std::uint16_t>(ResultStatus::Ok);
            for (std::size_t corner = 6; corner < 54; ++corner) block[corner] = 0x4500;  // float32 2048 mm, high words
            QVERIFY(earlierRun.writeResultBlock(block));
        }
        QCOMPARE(static_cast<ResultStatus>(plc.resultBlock()[1]), ResultStatus::Ok);
        wltcl::ui::DeviceSession session;
        session.connectDevices(settings, 0, QString(), nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<ResultStatus>(plc.resultBlock()[1]), ResultStatus::None, 15000);
        const ResultBlock cleared = plc.resultBlock();
        QCOMPARE(cleared[0], std::uint16_t{42});  // the sequence goes on, so a robot latching on it sees the change
        for (std::size_t corner = 6; corner < 54; ++corner) QCOMPARE(cleared[corner], std::uint16_t{0});
    }

    void aReconnectToThePlcLeavesNoEarlierCornersInItsBlock() {
        using wltcl::hardware::ResultStatus;
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(3));
        auto& plc = window.devices()->simulatedDevices()->plc();
        QTRY_VERIFY_WITH_TIMEOUT(window.locateAction()->isEnabled(), 15000);
        QSignalSpy located(&window, &MainWindow::locateFinished);
        window.locateAction()->trigger();
        QVERIFY(located.wait(60000));
        QCOMPARE(static_cast<ResultStatus>(plc.resultBlock()[1]), ResultStatus::Ok);
        plc.dropConnection();
        QTRY_COMPARE_WITH_TIMEOUT(static_cast<ResultStatus>(plc.resultBlock()[1]), ResultStatus::None, 15000);
        QTRY_VERIFY_WITH_TIMEOUT(window.locateAction()->isEnabled(), 15000);  // and the link is back
    }

    void scanShowsTheWholeBayInTheWorldFrame() {
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(4));
        QTRY_VERIFY_WITH_TIMEOUT(window.scanAction()->isEnabled(), 15000);
        QSignalSpy finished(&window, &MainWindow::scanFinished);
        window.scanAction()->trigger();
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.at(0).at(0).toBool(), true);
        // Ground points lie at z = 0 in the world frame the site defines.
        int ground = 0;
        for (const auto& point : window.cloud()) ground += std::abs(point.z) < 0.05f;
        QVERIFY2(ground > 10000, qPrintable(QString::number(ground)));
        QCOMPARE(window.lastScene().size(), window.cloud().size());  // kept for the site set-up, platform frame
        // The log tells how many scan lines made the cloud, and that a steady platform gives no warning.
        const QString log = window.logDock()->shownText();
        QVERIFY2(log.contains(QStringLiteral("off cruise speed, left out")), qPrintable(log));
        QVERIFY2(!log.contains(QStringLiteral("did not turn steadily")), qPrintable(log));
    }

    void aPlatformThatDoesNotTurnSteadilyIsWarnedAbout() {
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(4));
        QTRY_VERIFY_WITH_TIMEOUT(window.scanAction()->isEnabled(), 15000);
        window.devices()->simulatedDevices()->plc().setSpeedRipple(0.15);
        QSignalSpy finished(&window, &MainWindow::scanFinished);
        window.scanAction()->trigger();
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.at(0).at(0).toBool(), true);  // the scan itself still completes
        const QString log = window.logDock()->shownText();
        QVERIFY2(log.contains(QStringLiteral("WARNING")) && log.contains(QStringLiteral("did not turn steadily")), qPrintable(log));
    }

    void theCalibrationWizardRecordsAFullTurnWithTheDevices() {
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(10));
        QTRY_VERIFY_WITH_TIMEOUT(window.scanAction()->isEnabled(), 15000);
        wltcl::ui::CalibrationWizard wizard(window.devices());
        QSignalSpy recorded(window.devices(), &wltcl::ui::DeviceSession::sweepRecorded);
        QVERIFY(wizard.recordSweep());
        QVERIFY(!wizard.recordSweep());  // one at a time
        QVERIFY(recorded.wait(60000));
        QCOMPARE(wizard.sweeps().size(), std::size_t{1});
        // A full turn: the platform angles run from 0 to 360 degrees.
        const auto& angles = wizard.sweeps().front().angles;
        QVERIFY(angles.back().phi - angles.front().phi > 6.2);
        QVERIFY(wizard.sweeps().front().samples.size() > 100'000);
    }

    void cancelStopsARunningScan() {
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(5));
        QTRY_VERIFY_WITH_TIMEOUT(window.scanAction()->isEnabled(), 15000);
        QSignalSpy finished(&window, &MainWindow::scanFinished);
        window.scanAction()->trigger();
        // Cancel while the platform turns, not at a guessed moment.
        QTRY_COMPARE_WITH_TIMEOUT(window.deviceDock()->sweepText(), QStringLiteral("sweeping"), 15000);
        QVERIFY(window.isBusy());
        window.cancelLocate();
        QVERIFY(finished.wait(10000));
        QCOMPARE(finished.at(0).at(0).toBool(), false);
        QVERIFY(!window.isBusy());
        QVERIFY(window.scanAction()->isEnabled());
        QCOMPARE(window.deviceDock()->sweepText(), QStringLiteral("cancelled"));
    }

    void theSimulatedBayComesCommissionedAndABadSiteFileIsRefused() {
        MainWindow window;
        QVERIFY(window.connectSimulatedDevices(6));
        QTRY_VERIFY_WITH_TIMEOUT(window.scanAction()->isEnabled(), 15000);
        QVERIFY(window.devices()->notReadyReason(true).isEmpty());  // the simulated bay comes commissioned
        QVERIFY(!window.loadSiteFile(QStringLiteral("/nonexistent/site.json")));
    }
};

QTEST_MAIN(DeviceScanTest)
#include "device_scan_test.moc"
