#include "wltcl/ui/window/single_instance.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace wltcl::ui {

SingleInstance::SingleInstance(const QString& path) : lock_(std::make_unique<QLockFile>(path)) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    // Never stale by age (the application runs for weeks); a lock whose owner died is taken over
    // by QLockFile's check of the owner's pid, host and name.
    lock_->setStaleLockTime(0);
    claimed_ = lock_->tryLock(0);
    if (claimed_) return;
    qint64 pid = 0;
    QString host, application;
    if (lock_->error() == QLockFile::LockFailedError && lock_->getLockInfo(&pid, &host, &application)) {
        problem_ = QCoreApplication::translate(
                       "wltcl::ui::SingleInstance",
                       "WLTCL is already running (process %1 on %2). Two copies would both drive the platform and "
                       "both write the robot's result: use the window that is open.")
                       .arg(pid)
                       .arg(host);
    } else {
        problem_ = QCoreApplication::translate("wltcl::ui::SingleInstance", "Cannot claim %1: %2")
                       .arg(path)
                       .arg(lock_->error() == QLockFile::PermissionError ? QStringLiteral("permission denied")
                                                                          : QStringLiteral("unknown error"));
    }
}

}  // namespace wltcl::ui
