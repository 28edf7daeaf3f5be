#pragma once

#include <QObject>
#include <QString>

#include <atomic>

#include "wltcl/core/common/progress.h"

namespace wltcl::ui {

// The core's progress/cancel interface for work on a worker thread: reports arrive in the GUI
// thread as a signal; cancel() may be called from the GUI thread at any time.
class QtProgress final : public QObject, public core::Progress {
    Q_OBJECT
public:
    explicit QtProgress(QObject* parent = nullptr) : QObject(parent) {}

    void report(double fraction, std::string_view stage) override {
        emit progressed(static_cast<int>(fraction * 100.0), QString::fromUtf8(stage.data(), static_cast<int>(stage.size())));
    }
    bool cancelRequested() const override { return cancelled_.load(); }
    void cancel() { cancelled_.store(true); }
    void reset() { cancelled_.store(false); }

signals:
    void progressed(int percent, const QString& stage);

private:
    std::atomic<bool> cancelled_{false};
};

}  // namespace wltcl::ui
