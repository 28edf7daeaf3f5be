#include "wltcl/ui/window/device_status_dock.h"

#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QTime>
#include <QTimer>

#include <algorithm>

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
    heartbeat_ = new QLabel(QStringLiteral("—"), body);
    form->addRow(tr("PLC heartbeat"), heartbeat_);
    lidar_ = new QLabel(tr("No LiDAR configured"), body);
    lidar_->setWordWrap(true);
    form->addRow(tr("LiDAR"), lidar_);
    sweep_ = new QLabel(tr("idle"), body);
    sweepProgress_ = new QProgressBar(body);
    sweepProgress_->setRange(0, 100);
    sweepProgress_->setMaximumHeight(14);
    sweepProgress_->setTextVisible(false);
    form->addRow(tr("Sweep"), sweep_);
    form->addRow(QString(), sweepProgress_);
    fault_ = new QLabel(tr("none"), body);
    fault_->setWordWrap(true);
    form->addRow(tr("Last fault"), fault_);
    setWidget(body);
    ages_ = new QTimer(this);
    connect(ages_, &QTimer::timeout, this, &DeviceStatusDock::refreshAges);
    ages_->start(500);
}

void DeviceStatusDock::setLidarSource(std::function<LidarCounters()> source) {
    lidarSource_ = std::move(source);
    lastPackets_ = 0;
    refreshAges();
}

void DeviceStatusDock::refreshAges() {
    heartbeat_->setText(sinceStatus_.isValid() ? tr("%1 ms ago").arg(sinceStatus_.elapsed()) : QStringLiteral("—"));
    if (!lidarSource_) {
        lidar_->setText(tr("No LiDAR configured"));
        return;
    }
    const LidarCounters counters = lidarSource_();
    const double rate = static_cast<double>(counters.packets - std::min(lastPackets_, counters.packets)) * 1000.0 / ages_->interval();
    lastPackets_ = counters.packets;
    const bool silent = counters.microsecondsSinceLastPacket == 0 || counters.microsecondsSinceLastPacket > 1'000'000;
    lidar_->setText(silent ? tr("Silent (no packets for more than 1 s); %1 lost, %2 malformed").arg(counters.lost).arg(counters.malformed)
                           : tr("%1 packets/s; %2 lost, %3 malformed").arg(rate, 0, 'f', 0).arg(counters.lost).arg(counters.malformed));
    lidar_->setStyleSheet(silent ? QStringLiteral("color: #b00020") : QString());
}

void DeviceStatusDock::showSweep(const QString& state, int percent) {
    sweep_->setText(state);
    if (percent >= 0) sweepProgress_->setValue(std::clamp(percent, 0, 100));
}

void DeviceStatusDock::showFault(const QString& reason) {
    fault_->setText(QStringLiteral("%1  %2").arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), reason));
    fault_->setStyleSheet(QStringLiteral("color: #b00020"));
}

void DeviceStatusDock::attach(hardware::PlcLink* link, const QString& description) {
    description_ = description;
    sinceStatus_.invalidate();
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
    sinceStatus_.start();
    if (status.has(kFault)) showFault(tr("drive fault, code %1").arg(status.faultCode));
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
    sinceStatus_.invalidate();
    showFault(tr("PLC lost: %1").arg(reason));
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
QString DeviceStatusDock::lidarText() const { return lidar_->text(); }
QString DeviceStatusDock::heartbeatText() const { return heartbeat_->text(); }
QString DeviceStatusDock::sweepText() const { return sweep_->text(); }
QString DeviceStatusDock::faultText() const { return fault_->text(); }

}  // namespace wltcl::ui
