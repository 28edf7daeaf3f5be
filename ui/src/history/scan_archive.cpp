#include "wltcl/ui/history/scan_archive.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QStorageInfo>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/cloud_io.h"

namespace wltcl::ui {
namespace {

// A binary PCD holds x, y, z, intensity as 4-byte floats, plus its header.
constexpr qint64 kBytesPerPoint = 16;

}  // namespace

ScanArchive::ScanArchive(QString folder, int maximumScans, qint64 minimumFreeBytes)
    : folder_(std::move(folder)), maximumScans_(maximumScans), minimumFreeBytes_(minimumFreeBytes) {}

QString ScanArchive::keep(const core::Cloud& cloud, QString* problem) {
    if (maximumScans_ <= 0) return {};
    if (!QDir().mkpath(folder_)) {
        if (problem) *problem = QObject::tr("cannot create the scan folder %1").arg(folder_);
        return {};
    }
    const qint64 needed = static_cast<qint64>(cloud.size()) * kBytesPerPoint + minimumFreeBytes_;
    const QStorageInfo disk(folder_);
    if (disk.isValid() && disk.bytesAvailable() >= 0 && disk.bytesAvailable() < needed) {
        if (problem)
            *problem = QObject::tr("only %1 MB free on the disk of %2: the scan is not kept (the result is)")
                           .arg(disk.bytesAvailable() / (1024 * 1024))
                           .arg(folder_);
        return {};
    }
    const QString path = folder_ + QStringLiteral("/scan-%1.pcd")
                                       .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")));
    try {
        core::saveCloud(cloud, path.toStdString());
    } catch (const core::InputError& error) {
        if (problem) *problem = QString::fromUtf8(error.what());
        return {};
    }
    prune();
    return path;
}

int ScanArchive::prune() const {
    // The names carry the UTC time, so their order is the scans' order.
    const QStringList scans =
        QDir(folder_).entryList({QStringLiteral("scan-*.pcd")}, QDir::Files, QDir::Name);
    int removed = 0;
    for (int i = 0; i + maximumScans_ < scans.size(); ++i)
        removed += QFile::remove(folder_ + QLatin1Char('/') + scans[i]) ? 1 : 0;
    return removed;
}

}  // namespace wltcl::ui
