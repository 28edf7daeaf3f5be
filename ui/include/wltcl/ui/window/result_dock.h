#pragma once

#include <QDockWidget>

#include "wltcl/core/keypoints/locator_result.h"

class QLabel;
class QTableWidget;
class QPushButton;

namespace wltcl::ui {

// What the shift operator reads after "Locate truck": status in words, the 8 corners in the
// world frame in millimetres with their labels, the loadable region; copy and export.
class ResultDock : public QDockWidget {
    Q_OBJECT
public:
    explicit ResultDock(QWidget* parent = nullptr);

    void showResult(const core::LocatorResult& result);
    void clear();
    // The corners on screen and on the clipboard in millimetres (default) or metres; the
    // exported files keep their documented units.
    void setMetres(bool metres);
    bool metres() const { return metres_; }

    // Tab-separated label and x y z in the shown unit, one corner per line: what Copy puts on the clipboard.
    QString cornersAsText() const;
    bool exportJson(const QString& path) const;
    // label, x, y, z in mm: one line per corner, with a header line.
    bool exportCsv(const QString& path) const;

    QTableWidget* cornerTable() const { return table_; }
    QString statusText() const;

private:
    void fillCorners(const core::LocatorResult& result, bool candidate);
    QLabel* status_ = nullptr;
    QLabel* region_ = nullptr;
    QTableWidget* table_ = nullptr;
    QPushButton* copy_ = nullptr;
    QPushButton* export_ = nullptr;
    QPushButton* exportCsv_ = nullptr;
    core::LocatorResult last_;
    bool hasResult_ = false;
    bool metres_ = false;
};

}  // namespace wltcl::ui
