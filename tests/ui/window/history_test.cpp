#include <QFile>
#include <QTemporaryDir>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QtTest>

#include "wltcl/ui/history/run_history.h"
#include "wltcl/ui/history/scan_archive.h"

#include <limits>

using wltcl::ui::RunHistory;
using wltcl::ui::ScanArchive;

namespace {

wltcl::core::LocatorResult located() {
    wltcl::core::LocatorResult result;
    result.status = wltcl::core::LocateStatus::Located;
    result.timingMs["total"] = 42.0;
    return result;
}

QString journalMode(const QString& path) {
    QString mode;
    {
        QSqlDatabase database = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("mode"));
        database.setDatabaseName(path);
        if (database.open()) {
            QSqlQuery query(database);
            if (query.exec(QStringLiteral("PRAGMA journal_mode")) && query.next()) mode = query.value(0).toString();
        }
        database.close();
    }
    QSqlDatabase::removeDatabase(QStringLiteral("mode"));
    return mode;
}

}  // namespace

class HistoryTest : public QObject {
    Q_OBJECT
private slots:
    void runsAreStoredAndSurviveAReopen() {
        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("history.sqlite"));
        {
            RunHistory history(path);
            QVERIFY2(history.isOpen(), qPrintable(history.errorString()));
            QVERIFY(history.record(located(), QStringLiteral("/data/truck_7.pcd"), QStringLiteral("bay 3")));
            wltcl::core::LocatorResult failed;
            failed.reason = "fewer than 4 longitudinal edges found";
            QVERIFY(history.record(failed, QStringLiteral("/data/truck_8.pcd"), QStringLiteral("bay 3")));
        }
        // Written with a write-ahead log: a power cut mid-insert keeps the runs before it.
        QCOMPARE(journalMode(path), QStringLiteral("wal"));
        RunHistory again(path);
        const auto all = again.entries();
        QCOMPARE(all.size(), 2);
        QCOMPARE(all[0].cloudPath, QStringLiteral("/data/truck_8.pcd"));  // newest first
        QVERIFY(!all[0].located);
        QVERIFY(all[1].located);
        QCOMPARE(all[1].totalMs, 42.0);
        QVERIFY(all[1].resultJson.contains(QStringLiteral("\"status\": \"ok\"")));
        QCOMPARE(again.entries(10, QStringLiteral("edges")).size(), 1);
    }

    // A bay scans a truck every few minutes: the archive keeps the newest, and keeps the disk
    // from filling.
    void theScanArchiveKeepsTheNewestAndLeavesTheDiskRoom() {
        QTemporaryDir folder;
        wltcl::core::Cloud cloud;
        for (int i = 0; i < 100; ++i) {
            wltcl::core::Point p;
            p.x = static_cast<float>(i);
            cloud.push_back(p);
        }
        ScanArchive archive(folder.path(), 2, 0);
        QStringList kept;
        for (int i = 0; i < 3; ++i) {
            QString problem;
            kept << archive.keep(cloud, &problem);
            QVERIFY2(!kept.back().isEmpty(), qPrintable(problem));
            QTest::qWait(5);  // the names carry the time to the millisecond
        }
        QVERIFY(!QFile::exists(kept[0]));
        QVERIFY(QFile::exists(kept[1]));
        QVERIFY(QFile::exists(kept[2]));

        ScanArchive fullDisk(folder.path(), 10, std::numeric_limits<qint64>::max() / 2);
        QString problem;
        QVERIFY(fullDisk.keep(cloud, &problem).isEmpty());
        QVERIFY2(problem.contains(QStringLiteral("free on the disk")), qPrintable(problem));

        ScanArchive none(folder.path(), 0, 0);
        QVERIFY(none.keep(cloud, &problem).isEmpty());
    }

    void aCorruptDatabaseIsReportedNotFatal() {
        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("history.sqlite"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write(QByteArray(4096, 'x'));
        file.close();
        RunHistory history(path);
        QVERIFY(!history.isOpen());
        QVERIFY(history.errorString().contains(QStringLiteral("history.sqlite")));
        QVERIFY(!history.record(located(), QStringLiteral("x.pcd")));
        QVERIFY(history.entries().isEmpty());
    }

    void aNewerSchemaIsRefused() {
        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("history.sqlite"));
        {
            RunHistory history(path);
            QVERIFY(history.isOpen());
        }
        {
            QSqlDatabase database = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("raw"));
            database.setDatabaseName(path);
            QVERIFY(database.open());
            QSqlQuery(database).exec(QStringLiteral("PRAGMA user_version = 99"));
            database.close();
        }
        QSqlDatabase::removeDatabase(QStringLiteral("raw"));
        RunHistory history(path);
        QVERIFY(!history.isOpen());
        QVERIFY(history.errorString().contains(QStringLiteral("newer")));
    }
};

QTEST_MAIN(HistoryTest)
#include "history_test.moc"
