#pragma once

#include <QDockWidget>

#include <memory>

class QLineEdit;
class QTableWidget;
class QLabel;

namespace wltcl::ui {

class RunHistory;

// The history of locate runs: newest first, filtered as the operator types; a double click
// re-opens the run's cloud.
class HistoryDock : public QDockWidget {
    Q_OBJECT
public:
    HistoryDock(std::shared_ptr<RunHistory> history, QWidget* parent = nullptr);

    void refresh();
    QTableWidget* table() const { return table_; }

signals:
    void openCloudRequested(const QString& path);

private:
    std::shared_ptr<RunHistory> history_;
    QLineEdit* filter_ = nullptr;
    QTableWidget* table_ = nullptr;
    QLabel* problem_ = nullptr;
};

}  // namespace wltcl::ui
