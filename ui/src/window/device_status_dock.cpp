#include "wltcl/ui/window/device_status_dock.h"

#include <QFormLayout>
#include <QLabel>

#include "wltcl/hardware/plc/plc_link.h"

namespace wltcl::ui {

using namespace hardware::plc;

DeviceStatusDock::DeviceStatusDock(QWidget* parent) : QDockWidget(tr("Devices"), parent) {
    setObjectName(QStringLiteral("deviceStatusDock"));
    auto* body = new QWidget(this);
    auto* form = new QFormLayout(body);
    link_ = new QLabel(tr("No PLC configured"), body);
    angle_ = new QLabel(QStringLiteral("—"), body);
    state_ = new QLabel(QStringLiteral("—"), body);
    state_->setWordWrap(true);
    form->addRow(tr("PLC"), link_);
    form->addRow(tr("Platform angle"), angle_);
    form->addRow(tr("State"), state_);
    setWidget(body);
}

void DeviceStatusDock::attach(hardware::PlcLink* link, const QString& description) {
    description_ = description;
    if (!link) {
        showLink(tr("No PLC configured"), "#555555");
        angle_->setText(QStringLiteral("—"));
        state_->setText(QStringLiteral("—"));
        return;
    }
    showLink(tr("Connecting to %1...").arg(description_), "#8a6d00");
    connect(link, &hardware::PlcLink::statusChanged, this, &DeviceStatusDock::showStatus, Qt::QueuedConnection);
    connect(link, &hardware::PlcLink::linkLost, this, &DeviceStatusDock::showLost, Qt::QueuedConnection);
    connect(link, &hardware::PlcLink::linkRestored, this,
            [this] { showLink(tr("Connected to %1").arg(description_), "#1b7f1b"); }, Qt::QueuedConnection);
}

void DeviceStatusDock::showStatus(const hardware::PlcStatus& status) {
    angle_->setText(tr("%1°").arg(status.angleMdeg / 1000.0, 0, 'f', 3));
    if (status.has(kEstopActive)) {
        state_->setText(tr("Emergency stop pressed"));
    } else if (status.has(kFault)) {
        state_->setText(tr("Fault, code %1: reset it at the PLC").arg(status.faultCode));
    } else if (status.has(kPcCommLost)) {
        state_->setText(tr("The PLC lost this PC's heartbeat; reset the fault"));
    } else if (status.has(kSweepActive)) {
        state_->setText(tr("Sweeping"));
    } else if (status.has(kMoving)) {
        state_->setText(tr("Moving"));
    } else if (!status.has(kEnabled)) {
        state_->setText(tr("Drive disabled"));
    } else if (!status.has(kHomed)) {
        state_->setText(tr("Not homed"));
    } else {
        state_->setText(tr("Ready for a scan"));
    }
}

void DeviceStatusDock::showLost(const QString& reason) {
    showLink(tr("PLC lost: %1").arg(reason), "#b00020");
    angle_->setText(QStringLiteral("—"));
    state_->setText(tr("Unknown: the platform state cannot be read"));
}

void DeviceStatusDock::showLink(const QString& text, const char* colour) {
    link_->setText(text);
    link_->setStyleSheet(QStringLiteral("color: %1; font-weight: bold;").arg(QLatin1String(colour)));
}

QString DeviceStatusDock::linkText() const { return link_->text(); }
QString DeviceStatusDock::angleText() const { return angle_->text(); }
QString DeviceStatusDock::stateText() const { return state_->text(); }

}  // namespace wltcl::ui
