#include "wltcl/ui/window/result_dock.h"

#include <QApplication>
#include <QColor>
#include <QClipboard>
#include <QFileDialog>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cstdio>

#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/keypoints/locator_result_json.h"

namespace wltcl::ui {

ResultDock::ResultDock(QWidget* parent) : QDockWidget(tr("Result"), parent) {
    setObjectName(QStringLiteral("resultDock"));
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    status_ = new QLabel(tr("No result yet. Press Locate truck."), body);
    status_->setWordWrap(true);
    region_ = new QLabel(body);
    table_ = new QTableWidget(8, 4, body);
    table_->setHorizontalHeaderLabels({tr("Corner"), tr("x (mm)"), tr("y (mm)"), tr("z (mm)")});
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    copy_ = new QPushButton(tr("Copy corners"), body);
    export_ = new QPushButton(tr("Export JSON..."), body);
    exportCsv_ = new QPushButton(tr("Export CSV..."), body);
    copy_->setEnabled(false);
    export_->setEnabled(false);
    exportCsv_->setEnabled(false);
    connect(exportCsv_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export corners"), QString(), tr("CSV (*.csv)"));
        if (!path.isEmpty()) exportCsv(path);
    });
    connect(copy_, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(cornersAsText()); });
    connect(export_, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export result"), QString(), tr("JSON (*.json)"));
        if (!path.isEmpty()) exportJson(path);
    });
    layout->addWidget(status_);
    layout->addWidget(table_);
    layout->addWidget(region_);
    layout->addWidget(copy_);
    layout->addWidget(export_);
    layout->addWidget(exportCsv_);
    setWidget(body);
}

void ResultDock::clear() {
    hasResult_ = false;
    table_->clearContents();
    status_->setText(tr("No result yet. Press Locate truck."));
    region_->clear();
    copy_->setEnabled(false);
    export_->setEnabled(false);
    exportCsv_->setEnabled(false);
}

void ResultDock::fillCorners(const core::LocatorResult& result, bool candidate) {
    for (int i = 0; i < 8; ++i) {
        auto item = [&](const QString& text) {
            auto* cell = new QTableWidgetItem(text);
            if (candidate) cell->setForeground(QColor(0x80, 0x80, 0x80));
            return cell;
        };
        const auto& corner = result.keyPoints[static_cast<std::size_t>(i)];
        table_->setItem(i, 0, item(QString::fromLatin1(core::kKeyPointLabels[static_cast<std::size_t>(i)])));
        for (int axis = 0; axis < 3; ++axis)
            table_->setItem(i, axis + 1, item(metres_ ? QString::number(corner[axis], 'f', 3)
                                                      : QString::number(corner[axis] * 1000.0, 'f', 0)));
    }
}

void ResultDock::showResult(const core::LocatorResult& result) {
    last_ = result;
    hasResult_ = true;
    table_->clearContents();
    export_->setEnabled(true);
    if (result.uncertain()) {
        // The candidate is shown so the operator can see what was found, but in grey and
        // without copy or CSV export: the robot was told "uncertain", and so is the operator.
        status_->setStyleSheet(QStringLiteral("color: #b36b00; font-weight: bold;"));
        status_->setText(tr("Uncertain, not sent to the robot (confidence %1): %2")
                             .arg(result.confidence, 0, 'f', 2)
                             .arg(QString::fromStdString(result.reason)));
        fillCorners(result, true);
        region_->clear();
        copy_->setEnabled(false);
        exportCsv_->setEnabled(false);
        return;
    }
    if (!result.located()) {
        status_->setStyleSheet(QStringLiteral("color: #b00020;"));
        status_->setText(tr("No compartment found: %1").arg(QString::fromStdString(result.reason)));
        region_->clear();
        copy_->setEnabled(false);
        exportCsv_->setEnabled(false);
        return;
    }
    status_->setStyleSheet(QStringLiteral("color: #1b7a1b;"));
    status_->setText(tr("Located a %1 truck in %2 ms (confidence %3).")
                         .arg(QString::fromStdString(result.bodyType))
                         .arg(result.timingMs.at("total"), 0, 'f', 0)
                         .arg(result.confidence, 0, 'f', 2));
    fillCorners(result, false);
    const auto& box = result.loadableRegion;
    QString text = tr("Loadable region %1 x %2 x %3 m, %4 m³, yaw %5°")
                       .arg(box.length, 0, 'f', 2)
                       .arg(box.width, 0, 'f', 2)
                       .arg(box.height, 0, 'f', 2)
                       .arg(box.volume, 0, 'f', 1)
                       .arg(box.yawDegrees, 0, 'f', 1);
    if (box.pitchDegrees != 0.0) text += tr(", on a slope of %1°").arg(box.pitchDegrees, 0, 'f', 1);
    region_->setText(text);
    copy_->setEnabled(true);
    exportCsv_->setEnabled(true);
}

void ResultDock::setMetres(bool metres) {
    metres_ = metres;
    if (metres) table_->setHorizontalHeaderLabels({tr("Corner"), tr("x (m)"), tr("y (m)"), tr("z (m)")});
    else table_->setHorizontalHeaderLabels({tr("Corner"), tr("x (mm)"), tr("y (mm)"), tr("z (mm)")});
    if (hasResult_) showResult(last_);
}

QString ResultDock::cornersAsText() const {
    QString text;
    for (int i = 0; i < table_->rowCount(); ++i) {
        QStringList cells;
        for (int c = 0; c < 4; ++c) cells << (table_->item(i, c) ? table_->item(i, c)->text() : QString());
        text += cells.join(QLatin1Char('\t')) + QLatin1Char('\n');
    }
    return text;
}

bool ResultDock::exportJson(const QString& path) const {
    if (!hasResult_) return false;
    try {
        core::writeTextAtomically(path.toStdString(), core::locatorResultToJson(last_) + "\n");
    } catch (const std::exception&) {
        return false;
    }
    return true;
}

bool ResultDock::exportCsv(const QString& path) const {
    if (!hasResult_ || !last_.located()) return false;
    std::string text = "corner,x_mm,y_mm,z_mm\n";
    for (std::size_t i = 0; i < 8; ++i) {
        char line[160];
        const auto& p = last_.keyPoints[i];
        std::snprintf(line, sizeof line, "%s,%.1f,%.1f,%.1f\n", core::kKeyPointLabels[i], p.x() * 1000, p.y() * 1000, p.z() * 1000);
        text += line;
    }
    try {
        core::writeTextAtomically(path.toStdString(), text);
    } catch (const std::exception&) {
        return false;
    }
    return true;
}

QString ResultDock::statusText() const { return status_->text(); }

}  // namespace wltcl::ui
