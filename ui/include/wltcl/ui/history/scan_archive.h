#pragma once

#include <QString>

#include "wltcl/core/common/point_types.h"

namespace wltcl::ui {

// The folder where every scanned cloud is kept, so the history can open it again. A busy bay
// scans a truck every few minutes, and a dense cloud is 10-20 MB: unbounded, the folder fills
// the disk in weeks. The archive keeps the newest `maximumScans` clouds, and it saves nothing
// while the disk has less than a safety margin free, so the history database, the settings and
// the results always have room.
class ScanArchive {
public:
    static constexpr int kDefaultMaximumScans = 500;
    static constexpr qint64 kMinimumFreeBytes = 512LL * 1024 * 1024;

    ScanArchive(QString folder, int maximumScans, qint64 minimumFreeBytes = kMinimumFreeBytes);

    // Saves the cloud as scan-<UTC time>.pcd and removes the oldest beyond the limit; the path,
    // or empty with the reason in *problem. 0 scans kept: nothing is saved.
    QString keep(const core::Cloud& cloud, QString* problem);
    // Removes the oldest scans beyond the limit; how many went.
    int prune() const;

private:
    QString folder_;
    int maximumScans_;
    qint64 minimumFreeBytes_;
};

}  // namespace wltcl::ui
