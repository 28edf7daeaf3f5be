// The log dock: levels, a text filter, and a saved file for the service report.
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "wltcl/ui/window/log_dock.h"
#include "wltcl/ui/window/main_window.h"

using wltcl::ui::LogDock;

class LogTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void filtersByLevelAndTextAndSavesEverything() {
        LogDock log;
        log.add(QStringLiteral("Scan 1: 93 000 points"));
        log.add(QStringLiteral("PLC lost: connection reset"), LogDock::Level::Warning);
        log.add(QStringLiteral("Scan failed: emergency stop pressed"), LogDock::Level::Error);
        QCOMPARE(log.shownText().count(QLatin1Char('\n')), 2);  // three lines
        log.setFilter(LogDock::Level::Warning, {});
        QVERIFY(!log.shownText().contains(QStringLiteral("93 000")));
        QVERIFY(log.shownText().contains(QStringLiteral("WARNING  PLC lost")));
        log.setFilter(LogDock::Level::Info, QStringLiteral("EMERGENCY"));
        QVERIFY(log.shownText().contains(QStringLiteral("ERROR  Scan failed")));
        QVERIFY(!log.shownText().contains(QStringLiteral("PLC lost")));

        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("log.txt"));
        QVERIFY(log.saveTo(path));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll().count('\n'), 3);  // unfiltered
        QVERIFY(!log.saveTo(QStringLiteral("/proc/wltcl/log.txt")));  // not writable, even for root
        QVERIFY(log.lastError().contains(QStringLiteral("/proc/wltcl")));
    }

    void theWindowLogsErrorsAsErrors() {
        wltcl::ui::MainWindow window;
        QVERIFY(!window.openCloudFile(QStringLiteral("/nonexistent/truck.pcd")));
        window.logDock()->setFilter(LogDock::Level::Error, {});
        QVERIFY(window.logDock()->shownText().contains(QStringLiteral("truck.pcd")));
    }

    void theLogKeepsTheNewestEntries() {
        LogDock log;
        for (std::size_t i = 0; i < LogDock::kKeptEntries + 10; ++i) log.add(QStringLiteral("entry %1").arg(i));
        QVERIFY(!log.shownText().contains(QStringLiteral("entry 9\n")));
        QVERIFY(log.shownText().contains(QStringLiteral("entry %1").arg(LogDock::kKeptEntries + 9)));
    }
};

QTEST_MAIN(LogTest)
#include "log_test.moc"
