#pragma once

#include <QDockWidget>

#include "wltcl/hardware/plc/plc_client.h"

class QLabel;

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

    QString linkText() const;
    QString angleText() const;
    QString stateText() const;

private:
    void showStatus(const hardware::PlcStatus& status);
    void showLost(const QString& reason);
    void showLink(const QString& text, const char* colour);

    QLabel* link_ = nullptr;
    QLabel* angle_ = nullptr;
    QLabel* state_ = nullptr;
    QString description_;
};

}  // namespace wltcl::ui
