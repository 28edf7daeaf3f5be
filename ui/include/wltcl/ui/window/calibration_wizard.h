#pragma once

#include <QFutureWatcher>
#include <QWizard>

#include <optional>
#include <vector>

#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/measurement/raw_sweep.h"
#include "wltcl/core/world_frame/selection_region.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;

namespace wltcl::ui {

class CloudView;
class DeviceSession;
class QtProgress;

// The commissioning engineer's LiDAR calibration (calibration.md): a warm-up reminder, 360 deg
// sweeps of boards standing around the platform, the boards (found automatically or dragged
// around in the view), the solve with progress, the report (parameters with their uncertainty,
// RMS before and after, the two half-sweeps side by side before and after), and the calibration
// file saved with the previous one kept. Every page says what it still needs.
class CalibrationWizard : public QWizard {
    Q_OBJECT
public:
    enum Page { WarmUp, Sweeps, Boards, Solve, Report };

    // With devices, the sweeps page can record sweeps itself.
    explicit CalibrationWizard(DeviceSession* devices = nullptr, QWidget* parent = nullptr);
    ~CalibrationWizard() override;
    // Records one full-turn sweep with the devices (what the page's button does).
    bool recordSweep();

    // What the pages do, callable by tests as a user's clicks would.
    void confirmWarmUp(bool warm);
    bool addSweepFile(const QString& path);  // a raw sweep (.wraw) from wltcl-cli scan --raw-out
    void addSweep(core::RawSweep sweep, const QString& name);
    int findBoardsAutomatically();           // how many were found
    void addBoardFromView(const QRect& widgetRectangle);
    void clearBoards();
    void setOutputPath(const QString& path);

    const std::vector<core::RawSweep>& sweeps() const { return sweeps_; }
    const std::vector<core::SelectionRegion>& boards() const { return boards_; }
    const std::optional<core::CalibrationResult>& result() const { return result_; }
    QString problem() const { return problem_; }
    QString reportText() const;
    QString savedPath() const { return savedPath_; }

    // The solve runs off the GUI thread; solved() fires when it ends, with or without a result.
    void startSolve();
    bool isSolving() const { return solving_.isRunning(); }
    bool save();

signals:
    void solved(bool ok);
    void changed();

protected:
    void initializePage(int id) override;
    bool validateCurrentPage() override;

private:
    QWizardPage* warmUpPage();
    QWizardPage* sweepsPage();
    QWizardPage* boardsPage();
    QWizardPage* solvePage();
    QWizardPage* reportPage();
    void showCoarseCloud();
    void showReport();
    void onSolved();

    std::vector<core::RawSweep> sweeps_;
    std::vector<core::SelectionRegion> boards_;  // platform frame
    std::optional<core::CalibrationResult> result_;
    struct SolveOutcome {
        std::optional<core::CalibrationResult> result;
        QString problem;
    };
    QFutureWatcher<SolveOutcome> solving_;
    QString problem_, savedPath_;
    bool warm_ = false;

    DeviceSession* devices_ = nullptr;
    QtProgress* recording_ = nullptr;
    QCheckBox* warmCheck_ = nullptr;
    QListWidget* sweepList_ = nullptr;
    CloudView* boardView_ = nullptr;
    QLabel* boardsLabel_ = nullptr;
    QProgressBar* solveBar_ = nullptr;
    QLabel* solveLabel_ = nullptr;
    QLabel* report_ = nullptr;
    CloudView *before_ = nullptr, *after_ = nullptr;
    QLineEdit* output_ = nullptr;
};

}  // namespace wltcl::ui
