#pragma once

#include <QDockWidget>
#include <QElapsedTimer>

#include <cstdint>
#include <functional>

#include "wltcl/hardware/plc/plc_client.h"

class QLabel;
class QProgressBar;
class QTimer;

namespace wltcl::hardware {
class PlcLink;
}

namespace wltcl::ui {

// What the platform is doing, at a glance: link state in colour, the angle, the PLC's status
// bits, and any fault with its code. Fed by a PlcLink through queued connections.
class DeviceStatusDock : public QDockWidget {
    Q_OBJECT
public:
    explicit DeviceStatusDock(QWidget* parent = nullptr);

    // Follows `link`; null shows that no PLC is configured.
    void attach(hardware::PlcLink* link, const QString& description);

    // The LiDAR's counters, read twice a second from `source` (null: no LiDAR).
    struct LidarCounters {
        std::uint64_t packets = 0, lost = 0, malformed = 0;
        std::uint64_t microsecondsSinceLastPacket = 0;  // 0 before the first one
    };
    void setLidarSource(std::function<LidarCounters()> source);
    // The running scan: its state, progress (negative: unchanged) and, when one ends badly, the reason.
    void showSweep(const QString& state, int percent);
    void showFault(const QString& reason);

    QString linkText() const;
    QString angleText() const;
    QString stateText() const;
    QString lidarText() const;
    QString heartbeatText() const;
    QString sweepText() const;
    QString faultText() const;

private:
    void showStatus(const hardware::PlcStatus& status);
    void showLost(const QString& reason);
    void showLink(const QString& text, const char* colour);
    void refreshAges();

    QLabel* link_ = nullptr;
    QLabel* angle_ = nullptr;
    QLabel* state_ = nullptr;
    QLabel* lidar_ = nullptr;
    QLabel* heartbeat_ = nullptr;
    QLabel* sweep_ = nullptr;
    QProgressBar* sweepProgress_ = nullptr;
    QLabel* fault_ = nullptr;
    QTimer* ages_ = nullptr;
    QElapsedTimer sinceStatus_;
    std::function<LidarCounters()> lidarSource_;
    std::uint64_t lastPackets_ = 0;
    QString description_;
};

}  // namespace wltcl::ui
