#pragma once

#include <QMainWindow>
#include <QString>

#include "wltcl/core/common/point_types.h"

class QAction;

namespace wltcl::ui {

class CloudView;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    CloudView* cloudView() const { return view_; }
    const core::Cloud& cloud() const { return *cloud_; }

public slots:
    // Loads a PCD/PLY file into the view; returns false and tells the user why on failure.
    bool openCloudFile(const QString& path);

signals:
    void cloudLoaded(int pointCount);

private:
    void createActions();
    void chooseCloudFile();
    void showAbout();
    void reportError(const QString& title, const QString& message);

    CloudView* view_ = nullptr;
    core::Cloud::Ptr cloud_;
    QAction* openAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* aboutAction_ = nullptr;
    QString lastError_;
};

}  // namespace wltcl::ui
