// The operator's program stopped by a signal (systemd stopping the service, a shutdown, kill)
// while the platform sweeps: it must stop the platform before it exits, not leave it to finish
// its move unattended until the PLC's watchdog trips. Across processes, as in the field: the
// devices are a separate wltcl-sim, the platform is read through wltcl-cli plc.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <optional>

namespace {

const QString kBinaries = QStringLiteral(WLTCL_BINARY_DIR);

std::optional<QJsonObject> platformStatus(const QString& plc) {
    QProcess cli;
    cli.start(kBinaries + QStringLiteral("/wltcl-cli"), {QStringLiteral("plc"), QStringLiteral("--plc"), plc});
    if (!cli.waitForFinished(10000) || cli.exitCode() != 0) return std::nullopt;
    return QJsonDocument::fromJson(cli.readAllStandardOutput()).object();
}

bool sweeping(const QJsonObject& status) {
    return status.value(QStringLiteral("state")).toArray().contains(QStringLiteral("sweep_active")) &&
           status.value(QStringLiteral("speed_deg_per_s")).toDouble() != 0.0;
}

}  // namespace

class TerminationTest : public QObject {
    Q_OBJECT
private slots:
    void aTerminatedOperatorProgramStopsThePlatformBeforeItExits() {
        QTemporaryDir folder;
        const QString site = folder.filePath(QStringLiteral("site.json"));
        QProcess simulator;
        simulator.start(kBinaries + QStringLiteral("/wltcl-sim"),
                        {QStringLiteral("--plc-port"), QStringLiteral("0"), QStringLiteral("--lidar-destination"),
                         QStringLiteral("127.0.0.1:23891"), QStringLiteral("--seed"), QStringLiteral("6"),
                         QStringLiteral("--lidar-http-port"), QStringLiteral("0"), QStringLiteral("--site-out"), site});
        QVERIFY(simulator.waitForReadyRead(30000));
        const QString plc = QJsonDocument::fromJson(simulator.readLine()).object().value(QStringLiteral("plc")).toString();
        QVERIFY(!plc.isEmpty());

        // Its own settings and data folders, so the run neither reads nor changes the user's.
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert(QStringLiteral("XDG_CONFIG_HOME"), folder.filePath(QStringLiteral("config")));
        environment.insert(QStringLiteral("XDG_DATA_HOME"), folder.filePath(QStringLiteral("data")));
        QProcess operatorProgram;
        operatorProgram.setProcessEnvironment(environment);
        operatorProgram.start(kBinaries + QStringLiteral("/wltcl"),
                              {QStringLiteral("--offscreen"), QStringLiteral("--plc"), plc, QStringLiteral("--lidar-port"),
                               QStringLiteral("23891"), QStringLiteral("--site"), site, QStringLiteral("--locate")});
        QVERIFY(operatorProgram.waitForStarted(10000));

        // Terminate it in the sweep itself, found on the platform, not at a guessed moment.
        std::optional<QJsonObject> status;
        for (int attempt = 0; attempt < 600 && !(status && sweeping(*status)); ++attempt) {
            QTest::qWait(50);
            status = platformStatus(plc);
        }
        QVERIFY2(status && sweeping(*status), "the platform never swept");
        const int acknowledgedInTheSweep = status->value(QStringLiteral("command_acknowledged")).toInt();
        operatorProgram.terminate();  // SIGTERM
        QVERIFY(operatorProgram.waitForFinished(30000));
        QCOMPARE(operatorProgram.exitStatus(), QProcess::NormalExit);  // it quit, it was not killed
        QCOMPARE(operatorProgram.exitCode(), 0);

        // A command after the sweep's start was executed (the PLC's own watchdog stop is not one),
        // and the platform is at rest.
        const auto after = platformStatus(plc);
        QVERIFY(after);
        QVERIFY2(after->value(QStringLiteral("command_acknowledged")).toInt() != acknowledgedInTheSweep,
                 "no STOP reached the PLC after the sweep started");
        bool still = false;
        for (int attempt = 0; attempt < 40 && !still; ++attempt) {
            const auto now = platformStatus(plc);
            still = now && now->value(QStringLiteral("speed_deg_per_s")).toDouble() == 0.0;
            if (!still) QTest::qWait(50);
        }
        QVERIFY2(still, "the platform kept moving after the operator's program exited");
        simulator.terminate();
        QVERIFY(simulator.waitForFinished(10000));
    }
};

QTEST_GUILESS_MAIN(TerminationTest)
#include "termination_test.moc"
