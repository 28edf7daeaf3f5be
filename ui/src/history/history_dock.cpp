#include "wltcl/ui/history/history_dock.h"

#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QVBoxLayout>

#include "wltcl/ui/history/run_history.h"

namespace wltcl::ui {

HistoryDock::HistoryDock(std::shared_ptr<RunHistory> history, QWidget* parent)
    : QDockWidget(tr("History"), parent), history_(std::move(history)) {
    setObjectName(QStringLiteral("historyDock"));
    auto* body = new QWidget(this);
    auto* layout = new QVBoxLayout(body);
    filter_ = new QLineEdit(body);
    filter_->setPlaceholderText(tr("Filter by reason, site or file"));
    table_ = new QTableWidget(0, 4, body);
    table_->setHorizontalHeaderLabels({tr("Time"), tr("Result"), tr("Duration (ms)"), tr("Cloud")});
    table_->verticalHeader()->setVisible(false);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->horizontalHeader()->setStretchLastSection(true);
    problem_ = new QLabel(body);
    problem_->setWordWrap(true);
    layout->addWidget(filter_);
    layout->addWidget(table_);
    layout->addWidget(problem_);
    setWidget(body);
    connect(filter_, &QLineEdit::textChanged, this, &HistoryDock::refresh);
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int row, int) {
        if (auto* item = table_->item(row, 3)) emit openCloudRequested(item->text());
    });
    refresh();
}

void HistoryDock::refresh() {
    if (!history_->isOpen()) {
        problem_->setText(tr("History unavailable: %1").arg(history_->errorString()));
        return;
    }
    const auto entries = history_->entries(500, filter_->text());
    table_->setRowCount(entries.size());
    for (int row = 0; row < entries.size(); ++row) {
        const HistoryEntry& e = entries[row];
        table_->setItem(row, 0, new QTableWidgetItem(e.time.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"))));
        table_->setItem(row, 1, new QTableWidgetItem(e.located ? tr("located") : e.reason));
        table_->setItem(row, 2, new QTableWidgetItem(QString::number(e.totalMs, 'f', 0)));
        table_->setItem(row, 3, new QTableWidgetItem(e.cloudPath));
    }
}

}  // namespace wltcl::ui
