// `wltcl --offscreen --script`: the scripted run CI and smoke tests use.
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <random>

#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/simulation/truck_scene.h"

class ScriptTest : public QObject {
    Q_OBJECT
private slots:
    void aScriptLocatesAndWritesTheResult() {
        QTemporaryDir folder;
        std::mt19937_64 random(5012);
        const wltcl::core::YardSettings yard;
        const auto scene = wltcl::core::makeTruckScene(wltcl::core::SizeClass::Small, wltcl::core::BodyType::Fence, yard, random);
        const QString cloud = folder.filePath(QStringLiteral("truck.pcd"));
        wltcl::core::saveCloud(wltcl::core::scanVehicle(scene, wltcl::core::ScanVariant::Standard, yard, {}, 5012), cloud.toStdString());
        const QString script = folder.filePath(QStringLiteral("run.txt"));
        QFile file(script);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QStringLiteral("# smoke\nopen %1\nlocate\nsave-result %2\nsave-csv %3\nsave-cloud %4\nquit\n")
                       .arg(cloud, folder.filePath(QStringLiteral("r.json")), folder.filePath(QStringLiteral("c.csv")),
                            folder.filePath(QStringLiteral("copy.pcd")))
                       .toUtf8());
        file.close();
        QProcess wltcl;
        wltcl.start(QStringLiteral(WLTCL_BINARY_DIR "/wltcl"), {QStringLiteral("--offscreen"), QStringLiteral("--script"), script});
        QVERIFY(wltcl.waitForFinished(60000));
        QCOMPARE(wltcl.exitCode(), 0);
        QFile result(folder.filePath(QStringLiteral("r.json")));
        QVERIFY(result.open(QIODevice::ReadOnly));
        const QByteArray written = result.readAll();
        QVERIFY2(written.contains("\"status\": \"ok\""), written.left(2000).constData());
        QFile csv(folder.filePath(QStringLiteral("c.csv")));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll().count('\n'), 9);
        QCOMPARE(wltcl::core::loadCloud(folder.filePath(QStringLiteral("copy.pcd")).toStdString()).cloud->size(),
                 wltcl::core::loadCloud(cloud.toStdString()).cloud->size());
    }

    void aScriptScansTheSimulatedBayAndLocatesTheTruck() {
        QTemporaryDir folder;
        const QString script = folder.filePath(QStringLiteral("scan.txt"));
        QFile file(script);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QStringLiteral("scan\nsave-cloud %1\nlocate\nsave-result %2\nquit\n")
                       .arg(folder.filePath(QStringLiteral("bay.pcd")), folder.filePath(QStringLiteral("r.json")))
                       .toUtf8());
        file.close();
        QProcess wltcl;
        wltcl.start(QStringLiteral(WLTCL_BINARY_DIR "/wltcl"),
                    {QStringLiteral("--offscreen"), QStringLiteral("--simulated"), QStringLiteral("--seed"), QStringLiteral("9"),
                     QStringLiteral("--script"), script});
        QVERIFY(wltcl.waitForFinished(120000));
        QCOMPARE(wltcl.exitCode(), 0);
        QVERIFY(wltcl::core::loadCloud(folder.filePath(QStringLiteral("bay.pcd")).toStdString()).cloud->size() > 50000);
        QFile result(folder.filePath(QStringLiteral("r.json")));
        QVERIFY(result.open(QIODevice::ReadOnly));
        const QByteArray written = result.readAll();
        QVERIFY2(written.contains("\"status\": \"ok\""), written.left(2000).constData());
    }

    void aBadScriptStopsWithTheLineNumber() {
        QTemporaryDir folder;
        const QString script = folder.filePath(QStringLiteral("bad.txt"));
        QFile file(script);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("# nothing open yet\nlocate\n");
        file.close();
        QProcess wltcl;
        wltcl.start(QStringLiteral(WLTCL_BINARY_DIR "/wltcl"),
                    {QStringLiteral("--offscreen"), QStringLiteral("--no-devices"), QStringLiteral("--script"), script});
        QVERIFY(wltcl.waitForFinished(60000));
        QCOMPARE(wltcl.exitCode(), 2);
        QVERIFY(wltcl.readAllStandardError().contains("script line 2: locate needs an open cloud or devices"));
    }
};

QTEST_GUILESS_MAIN(ScriptTest)
#include "script_test.moc"
