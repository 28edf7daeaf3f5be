#include "wltcl/ui/history/run_history.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QUuid>
#include <QVariant>

#include "wltcl/core/keypoints/locator_result_json.h"

namespace wltcl::ui {

RunHistory::RunHistory(const QString& databasePath)
    : connection_(QStringLiteral("history-") + QUuid::createUuid().toString(QUuid::WithoutBraces)) {
    QSqlDatabase database = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), connection_);
    database.setDatabaseName(databasePath);
    // A locked database must not freeze the operator's window.
    database.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=500"));
    if (!database.open()) {
        error_ = QStringLiteral("%1: cannot open the history database (%2)").arg(databasePath, database.lastError().text());
        return;
    }
    open_ = migrate();
    if (!open_) {
        error_ = QStringLiteral("%1: %2").arg(databasePath, error_);
        return;
    }
    // Write-ahead logging: a power cut mid-insert leaves the last complete run in place, and a
    // reader (the history dialog, a script) never blocks the run being recorded. A file system
    // without shared memory keeps the default journal, which is still safe.
    QSqlQuery(database).exec(QStringLiteral("PRAGMA journal_mode=WAL"));
    QSqlQuery(database).exec(QStringLiteral("PRAGMA synchronous=NORMAL"));
}

RunHistory::~RunHistory() {
    { QSqlDatabase::database(connection_, false).close(); }
    QSqlDatabase::removeDatabase(connection_);
}

bool RunHistory::migrate() {
    QSqlQuery query(QSqlDatabase::database(connection_));
    if (!query.exec(QStringLiteral("PRAGMA user_version"))) {
        error_ = QStringLiteral("not a readable SQLite database (%1)").arg(query.lastError().text());
        return false;
    }
    const int version = query.next() ? query.value(0).toInt() : 0;
    if (version > kSchemaVersion) {
        error_ = QStringLiteral("history schema %1 is newer than this program's %2").arg(version).arg(kSchemaVersion);
        return false;
    }
    if (version == kSchemaVersion) return true;
    const bool ok = query.exec(QStringLiteral(
                        "CREATE TABLE IF NOT EXISTS runs (id INTEGER PRIMARY KEY AUTOINCREMENT, time TEXT NOT NULL, "
                        "site TEXT, calibration TEXT, located INTEGER NOT NULL, reason TEXT, cloud TEXT, "
                        "total_ms REAL, result TEXT)")) &&
                    query.exec(QStringLiteral("CREATE INDEX IF NOT EXISTS runs_time ON runs(time)")) &&
                    query.exec(QStringLiteral("PRAGMA user_version = %1").arg(kSchemaVersion));
    if (!ok) error_ = QStringLiteral("cannot create the history tables (%1)").arg(query.lastError().text());
    return ok;
}

bool RunHistory::record(const core::LocatorResult& result, const QString& cloudPath, const QString& site,
                        const QString& calibration) {
    if (!open_) return false;
    QSqlQuery query(QSqlDatabase::database(connection_));
    query.prepare(QStringLiteral("INSERT INTO runs (time, site, calibration, located, reason, cloud, total_ms, result) "
                                 "VALUES (?, ?, ?, ?, ?, ?, ?, ?)"));
    query.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs));
    query.addBindValue(site);
    query.addBindValue(calibration);
    query.addBindValue(result.located() ? 1 : 0);
    query.addBindValue(QString::fromStdString(result.reason));
    query.addBindValue(cloudPath);
    query.addBindValue(result.timingMs.count("total") ? result.timingMs.at("total") : 0.0);
    query.addBindValue(QString::fromStdString(core::locatorResultToJson(result, false)));
    if (!query.exec()) {
        error_ = QStringLiteral("cannot store the run (%1)").arg(query.lastError().text());
        return false;
    }
    return true;
}

QVector<HistoryEntry> RunHistory::entries(int limit, const QString& filter) const {
    QVector<HistoryEntry> result;
    if (!open_) return result;
    QSqlQuery query(QSqlDatabase::database(connection_));
    query.prepare(QStringLiteral("SELECT id, time, site, calibration, located, reason, cloud, total_ms, result FROM runs "
                                 "WHERE ? = '' OR reason LIKE ? OR site LIKE ? OR cloud LIKE ? ORDER BY id DESC LIMIT ?"));
    const QString pattern = QLatin1Char('%') + filter + QLatin1Char('%');
    query.addBindValue(filter);
    query.addBindValue(pattern);
    query.addBindValue(pattern);
    query.addBindValue(pattern);
    query.addBindValue(limit);
    if (!query.exec()) return result;
    while (query.next()) {
        HistoryEntry entry;
        entry.id = query.value(0).toLongLong();
        entry.time = QDateTime::fromString(query.value(1).toString(), Qt::ISODateWithMs);
        entry.site = query.value(2).toString();
        entry.calibration = query.value(3).toString();
        entry.located = query.value(4).toInt() != 0;
        entry.reason = query.value(5).toString();
        entry.cloudPath = query.value(6).toString();
        entry.totalMs = query.value(7).toDouble();
        entry.resultJson = query.value(8).toString();
        result.push_back(entry);
    }
    return result;
}

}  // namespace wltcl::ui
