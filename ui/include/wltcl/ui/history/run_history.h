#pragma once

#include <QDateTime>
#include <QSqlDatabase>
#include <QString>
#include <QVector>

#include "wltcl/core/keypoints/locator_result.h"

namespace wltcl::ui {

// One stored locate run.
struct HistoryEntry {
    qint64 id = 0;
    QDateTime time;
    QString site;
    QString calibration;
    bool located = false;
    QString reason;
    QString cloudPath;
    double totalMs = 0.0;
    QString resultJson;  // the full result, corners included
};

// Every locate run in an embedded SQLite database (schema versioned). A corrupt, locked or
// unwritable database is reported through errorString() and the application carries on
// without history.
class RunHistory {
public:
    static constexpr int kSchemaVersion = 1;

    explicit RunHistory(const QString& databasePath);
    ~RunHistory();

    bool isOpen() const { return open_; }
    QString errorString() const { return error_; }

    bool record(const core::LocatorResult& result, const QString& cloudPath, const QString& site = {},
                const QString& calibration = {});
    // Newest first; `filter` matches reason, site or cloud path (empty: all).
    QVector<HistoryEntry> entries(int limit = 200, const QString& filter = {}) const;

private:
    bool migrate();

    QString connection_;
    bool open_ = false;
    QString error_;
};

}  // namespace wltcl::ui
