// The operator's device dock against the simulated PLC over Modbus TCP on loopback.
#include <QtTest>

#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/ui/window/device_status_dock.h"
#include "wltcl/ui/window/main_window.h"

class DeviceStatusTest : public QObject {
    Q_OBJECT
private slots:
    void withoutAPlcTheDockSaysSo() {
        wltcl::ui::MainWindow window;
        QVERIFY(window.deviceDock()->linkText().contains(QStringLiteral("No PLC")));
    }

    void showsTheLiveAngleAndStateOfThePlatform() {
        wltcl::hardware::PlcEmulator plc;
        QVERIFY(plc.start());
        wltcl::ui::MainWindow window;
        wltcl::hardware::PlcClient::Settings settings;
        settings.port = plc.port();
        window.connectPlc(settings);
        auto* dock = window.deviceDock();
        QTRY_VERIFY_WITH_TIMEOUT(dock->linkText().startsWith(QStringLiteral("Connected")), 10000);
        QTRY_COMPARE_WITH_TIMEOUT(dock->angleText(), QStringLiteral("12.345°"), 10000);  // the unhomed platform
        QCOMPARE(dock->stateText(), QStringLiteral("Drive disabled"));
        plc.setEmergencyStop(true);
        QTRY_COMPARE_WITH_TIMEOUT(dock->stateText(), QStringLiteral("Emergency stop pressed"), 10000);
    }

    void aLostPlcTurnsThePlatformStateUnknown() {
        auto plc = std::make_unique<wltcl::hardware::PlcEmulator>();
        QVERIFY(plc->start());
        wltcl::ui::MainWindow window;
        wltcl::hardware::PlcClient::Settings settings;
        settings.port = plc->port();
        settings.responseTimeout = std::chrono::milliseconds(300);
        window.connectPlc(settings);
        auto* dock = window.deviceDock();
        QTRY_VERIFY_WITH_TIMEOUT(dock->linkText().startsWith(QStringLiteral("Connected")), 10000);
        plc.reset();
        QTRY_VERIFY_WITH_TIMEOUT(dock->linkText().startsWith(QStringLiteral("PLC lost")), 10000);
        QVERIFY(dock->stateText().startsWith(QStringLiteral("Unknown")));
        QCOMPARE(dock->angleText(), QStringLiteral("—"));
    }

    void theBuiltInSimulatedPlcConnects() {
        wltcl::ui::MainWindow window;
        QVERIFY(window.connectSimulatedDevices());
        QTRY_VERIFY_WITH_TIMEOUT(window.deviceDock()->linkText().startsWith(QStringLiteral("Connected to simulated bay")), 10000);
    }
};

QTEST_MAIN(DeviceStatusTest)
#include "device_status_test.moc"
