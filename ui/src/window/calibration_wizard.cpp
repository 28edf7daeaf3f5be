#include "wltcl/core/measurement/raw_sweep_file.h"
#include "wltcl/ui/window/calibration_wizard.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

#include "wltcl/core/calibration/board_finder.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/geometry/cloud_transform.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/core/world_frame/site_setup.h"
#include "wltcl/ui/jobs/qt_progress.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/window/device_session.h"

namespace wltcl::ui {
namespace {

constexpr double kDegrees = 180.0 / M_PI;

// A page whose Next button follows a condition the wizard re-checks after every change.
class CheckedPage final : public QWizardPage {
public:
    CheckedPage(std::function<bool()> complete, CalibrationWizard* wizard) : complete_(std::move(complete)) {
        connect(wizard, &CalibrationWizard::changed, this, &QWizardPage::completeChanged);
    }
    bool isComplete() const override { return complete_(); }

private:
    std::function<bool()> complete_;
};

core::Cloud turnedUp(const core::Cloud& cloud) { return core::transformCloud(cloud, core::zUpFromPlatform()); }

// Both halves of every sweep, the first half dim and the second bright (intensity 0 and 255), so
// with intensity colouring a board seen twice shows as two colours until the mounting is right.
core::Cloud halvesCloud(const std::vector<core::RawSweep>& sweeps, const core::LidarMounting& mounting) {
    core::Cloud both;
    for (const auto& sweep : sweeps) {
        const auto halves = core::splitSweepHalves(sweep);
        for (int h = 0; h < 2; ++h) {
            core::Cloud half = core::assembleSweep(halves[static_cast<std::size_t>(h)], mounting);
            for (auto& p : half) p.intensity = h == 0 ? 0.0f : 255.0f;
            both += half;
        }
    }
    return turnedUp(both);
}

CloudColouring halvesColouring() {
    CloudColouring colouring;
    colouring.mode = CloudColouring::Mode::Intensity;
    colouring.automaticRange = false;
    colouring.low = 0.0;
    colouring.high = 255.0;
    return colouring;
}

}  // namespace

CalibrationWizard::CalibrationWizard(DeviceSession* devices, QWidget* parent)
    // The recording's progress lives with the devices: a job may outlive a closed wizard.
    : QWizard(parent), devices_(devices), recording_(new QtProgress(devices ? static_cast<QObject*>(devices) : this)) {
    setWindowTitle(tr("LiDAR calibration"));
    resize(1000, 700);
    setPage(WarmUp, warmUpPage());
    setPage(Sweeps, sweepsPage());
    setPage(Boards, boardsPage());
    setPage(Solve, solvePage());
    setPage(Report, reportPage());
    connect(&solving_, &QFutureWatcher<SolveOutcome>::finished, this, &CalibrationWizard::onSolved);
}

CalibrationWizard::~CalibrationWizard() { recording_->cancel(); }

QWizardPage* CalibrationWizard::warmUpPage() {
    auto* page = new CheckedPage([this] { return warm_; }, this);
    page->setTitle(tr("Warm-up"));
    auto* layout = new QVBoxLayout(page);
    auto* text = new QLabel(tr("The LiDAR's ranges drift for about an hour after it is switched on. Calibrate only "
                               "after it has been running for at least an hour, or the calibration will carry the drift."));
    text->setWordWrap(true);
    layout->addWidget(text);
    warmCheck_ = new QCheckBox(tr("The LiDAR has been running for at least an hour"));
    connect(warmCheck_, &QCheckBox::toggled, this, &CalibrationWizard::confirmWarmUp);
    layout->addWidget(warmCheck_);
    layout->addStretch();
    return page;
}

QWizardPage* CalibrationWizard::sweepsPage() {
    auto* page = new CheckedPage([this] { return !sweeps_.empty(); }, this);
    page->setTitle(tr("Board sweeps"));
    page->setSubTitle(tr("Stand flat boards (about 1 x 1 m) around the platform at 1.5-3 m, facing it, tilted differently, "
                         "then record full 360° sweeps: wltcl-cli scan --start 0 --end 360 --raw-out SWEEP.wraw. "
                         "Several boards per sweep, one or more sweeps."));
    auto* layout = new QVBoxLayout(page);
    sweepList_ = new QListWidget(page);
    layout->addWidget(sweepList_);
    auto* add = new QPushButton(tr("Add raw sweeps..."));
    connect(add, &QPushButton::clicked, this, [this] {
        for (const QString& path : QFileDialog::getOpenFileNames(this, tr("Raw sweeps"), {}, tr("Raw sweeps (*.wraw)"))) addSweepFile(path);
    });
    auto* record = new QPushButton(tr("Record a 360° sweep now"));
    record->setEnabled(devices_ && devices_->notReadyReason(false).isEmpty());
    record->setToolTip(record->isEnabled() ? tr("Turn the platform once with the boards in place (48 s)")
                                           : devices_ ? devices_->notReadyReason(false) : tr("No devices connected"));
    auto* recordProgress = new QProgressBar(page);
    recordProgress->hide();
    connect(recording_, &QtProgress::progressed, recordProgress, &QProgressBar::setValue);
    connect(record, &QPushButton::clicked, this, [this, record, recordProgress] {
        if (recordSweep()) record->setEnabled(false), recordProgress->show();
    });
    if (devices_) {
        connect(devices_, &DeviceSession::sweepRecorded, this, [this, record, recordProgress](const std::shared_ptr<const core::RawSweep>& sweep) {
            recordProgress->hide();
            record->setEnabled(true);
            addSweep(*sweep, tr("recorded sweep %1").arg(sweeps_.size() + 1));
        });
        connect(devices_, &DeviceSession::recordingFailed, this, [this, record, recordProgress](const QString& reason) {
            recordProgress->hide();
            record->setEnabled(true);
            sweepList_->addItem(tr("Recording failed: %1").arg(reason));
        });
    }
    layout->addWidget(add);
    layout->addWidget(record);
    layout->addWidget(recordProgress);
    return page;
}

QWizardPage* CalibrationWizard::boardsPage() {
    auto* page = new CheckedPage([this] { return !boards_.empty(); }, this);
    page->setTitle(tr("Boards"));
    page->setSubTitle(tr("Find the boards automatically, or drag a rectangle around each board in the view."));
    auto* layout = new QVBoxLayout(page);
    boardView_ = new CloudView(page);
    boardView_->setRubberBandSelection(true);
    connect(boardView_, &CloudView::rubberBandDrawn, this, &CalibrationWizard::addBoardFromView);
    layout->addWidget(boardView_, 1);
    auto* row = new QHBoxLayout;
    auto* automatic = new QPushButton(tr("Find boards automatically"));
    connect(automatic, &QPushButton::clicked, this, [this] { findBoardsAutomatically(); });
    auto* clear = new QPushButton(tr("Clear boards"));
    connect(clear, &QPushButton::clicked, this, &CalibrationWizard::clearBoards);
    boardsLabel_ = new QLabel;
    row->addWidget(automatic);
    row->addWidget(clear);
    row->addWidget(boardsLabel_, 1);
    layout->addLayout(row);
    return page;
}

QWizardPage* CalibrationWizard::solvePage() {
    auto* page = new CheckedPage([this] { return result_.has_value() && !solving_.isRunning(); }, this);
    page->setTitle(tr("Solve"));
    auto* layout = new QVBoxLayout(page);
    solveBar_ = new QProgressBar(page);
    solveLabel_ = new QLabel(page);
    solveLabel_->setWordWrap(true);
    layout->addWidget(solveBar_);
    layout->addWidget(solveLabel_);
    layout->addStretch();
    return page;
}

QWizardPage* CalibrationWizard::reportPage() {
    auto* page = new CheckedPage([this] { return result_.has_value() && !output_->text().trimmed().isEmpty(); }, this);
    page->setTitle(tr("Report"));
    page->setFinalPage(true);
    auto* layout = new QVBoxLayout(page);
    report_ = new QLabel(page);
    report_->setWordWrap(true);
    report_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(report_);
    auto* views = new QHBoxLayout;
    auto* beforeColumn = new QVBoxLayout;
    auto* afterColumn = new QVBoxLayout;
    before_ = new CloudView(page);
    after_ = new CloudView(page);
    beforeColumn->addWidget(new QLabel(tr("Before: the two half-sweeps (dark, bright) lie apart")));
    beforeColumn->addWidget(before_, 1);
    afterColumn->addWidget(new QLabel(tr("After: they coincide")));
    afterColumn->addWidget(after_, 1);
    views->addLayout(beforeColumn);
    views->addLayout(afterColumn);
    layout->addLayout(views, 1);
    auto* saveRow = new QHBoxLayout;
    output_ = new QLineEdit(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/calibration.json"));
    connect(output_, &QLineEdit::textChanged, this, &CalibrationWizard::changed);
    saveRow->addWidget(new QLabel(tr("Save to (the previous file is kept as .previous)")));
    saveRow->addWidget(output_, 1);
    layout->addLayout(saveRow);
    return page;
}

bool CalibrationWizard::recordSweep() {
    recording_->reset();
    return devices_ && devices_->recordCalibrationSweep(recording_);
}

void CalibrationWizard::confirmWarmUp(bool warm) {
    warm_ = warm;
    if (warmCheck_->isChecked() != warm) warmCheck_->setChecked(warm);
    emit changed();
}

void CalibrationWizard::addSweep(core::RawSweep sweep, const QString& name) {
    sweepList_->addItem(tr("%1: %n samples", nullptr, static_cast<int>(sweep.samples.size())).arg(name));
    sweeps_.push_back(std::move(sweep));
    result_.reset();
    emit changed();
}

bool CalibrationWizard::addSweepFile(const QString& path) {
    try {
        addSweep(core::loadRawSweep(path.toStdString()), path);
    } catch (const core::InputError& error) {
        problem_ = QString::fromUtf8(error.what());
        sweepList_->addItem(tr("Refused: %1").arg(problem_));
        return false;
    }
    return true;
}

void CalibrationWizard::showCoarseCloud() {
    core::Cloud coarse;
    for (const auto& sweep : sweeps_) coarse += core::assembleSweep(sweep, core::LidarMounting{});
    boardView_->showCloud(turnedUp(coarse));
    std::vector<Eigen::Vector3d> centres;
    for (const auto& board : boards_) {
        // The box centre (automatic boards) in the view frame.
        if (board.kind == core::SelectionRegion::Kind::Box) centres.push_back(core::zUpFromPlatform() * (0.5 * (board.low + board.high)));
    }
    boardView_->showMarkers(centres);
    boardsLabel_->setText(tr("%n boards", nullptr, static_cast<int>(boards_.size())));
}

int CalibrationWizard::findBoardsAutomatically() {
    core::Cloud coarse;
    for (const auto& sweep : sweeps_) coarse += core::assembleSweep(sweep, core::LidarMounting{});
    boards_ = core::findCalibrationBoards(coarse);
    result_.reset();
    showCoarseCloud();
    emit changed();
    return static_cast<int>(boards_.size());
}

void CalibrationWizard::addBoardFromView(const QRect& widgetRectangle) {
    // The view shows the platform frame turned z-up; boards are kept in the platform frame.
    boards_.push_back(core::transformRegion(boardView_->selectionFrustum(widgetRectangle), core::zUpFromPlatform().inverse()));
    result_.reset();
    boardsLabel_->setText(tr("%n boards", nullptr, static_cast<int>(boards_.size())));
    emit changed();
}

void CalibrationWizard::clearBoards() {
    boards_.clear();
    result_.reset();
    showCoarseCloud();
    emit changed();
}

void CalibrationWizard::initializePage(int id) {
    if (id == Boards) showCoarseCloud();
    if (id == Solve && !result_) startSolve();
    if (id == Report) showReport();
    QWizard::initializePage(id);
}

bool CalibrationWizard::validateCurrentPage() {
    if (currentId() == Report && !save()) return false;
    return QWizard::validateCurrentPage();
}

void CalibrationWizard::startSolve() {
    if (solving_.isRunning()) return;
    problem_.clear();
    solveBar_->setRange(0, 0);  // busy: the solve takes a fraction of a second to a few seconds
    solveLabel_->setText(tr("Solving for the mounting with %n boards...", nullptr, static_cast<int>(boards_.size())));
    const auto sweeps = sweeps_;
    const auto boards = boards_;
    solving_.setFuture(QtConcurrent::run([sweeps, boards]() {
        SolveOutcome outcome;
        try {
            outcome.result = core::calibratePlatform(sweeps, boards, core::CalibrationSettings{});
        } catch (const core::InputError& error) {
            outcome.problem = QString::fromUtf8(error.what());
        }
        return outcome;
    }));
    emit changed();
}

void CalibrationWizard::onSolved() {
    const SolveOutcome outcome = solving_.result();
    result_ = outcome.result;
    problem_ = outcome.problem;
    solveBar_->setRange(0, 1);
    solveBar_->setValue(1);
    if (!result_) {
        solveLabel_->setText(tr("The solve failed: %1").arg(problem_));
        emit changed();
        emit solved(false);
        return;
    }
    solveLabel_->setText(tr("Solved in %n iterations. Next shows the report.", nullptr, result_->iterations));
    emit changed();
    emit solved(true);
}

QString CalibrationWizard::reportText() const {
    if (!result_) return {};
    const core::CalibrationResult& r = *result_;
    const auto& w = r.mounting.rotation;
    const auto& t = r.mounting.translation;
    const auto sigma = [&](int i, double scale) {
        return std::isnan(r.sigma[static_cast<std::size_t>(i)]) ? tr("not claimed") : QString::number(r.sigma[static_cast<std::size_t>(i)] * scale, 'f', 3);
    };
    QString text = tr("w_x %1° (± %2), w_z %3° (± %4), t_x %5 mm (± %6), t_z %7 mm (± %8); w_y %9° and t_y %10 mm held.")
                       .arg(w.x() * kDegrees, 0, 'f', 3).arg(sigma(0, kDegrees))
                       .arg(w.z() * kDegrees, 0, 'f', 3).arg(sigma(1, kDegrees))
                       .arg(t.x() * 1000.0, 0, 'f', 1).arg(sigma(2, 1000.0))
                       .arg(t.z() * 1000.0, 0, 'f', 1).arg(sigma(3, 1000.0))
                       .arg(w.y() * kDegrees, 0, 'f', 3).arg(t.y() * 1000.0, 0, 'f', 1);
    text += QStringLiteral("\n") + tr("Board flatness RMS %1 mm before, %2 mm after; half-sweep overlap %3 mm before, %4 mm after.")
                                       .arg(r.rmsBefore * 1000.0, 0, 'f', 1).arg(r.rmsAfter * 1000.0, 0, 'f', 1)
                                       .arg(r.overlapBefore * 1000.0, 0, 'f', 1).arg(r.overlapAfter * 1000.0, 0, 'f', 1);
    if (!r.observable) text += QStringLiteral("\n") + tr("Planarity only: the sweeps do not determine every parameter.");
    return text;
}

void CalibrationWizard::showReport() {
    report_->setText(reportText());
    if (!result_) return;
    before_->setColouring(halvesColouring());
    after_->setColouring(halvesColouring());
    before_->showCloud(halvesCloud(sweeps_, core::LidarMounting{}));
    after_->showCloud(halvesCloud(sweeps_, result_->mounting));
    before_->setCameraPreset(CloudView::CameraPreset::Top);
    after_->setCameraPreset(CloudView::CameraPreset::Top);
}

void CalibrationWizard::setOutputPath(const QString& path) { output_->setText(path); }

bool CalibrationWizard::save() {
    if (!result_) return false;
    const QString path = output_->text().trimmed();
    try {
        const std::string created = core::utcNow();
        core::writeTextAtomically(path.toStdString(), core::calibrationToJson(*result_, "calibration-" + created, created) + "\n",
                                  /*keepPrevious=*/true);
    } catch (const core::InputError& error) {
        problem_ = QString::fromUtf8(error.what());
        report_->setText(reportText() + QStringLiteral("\n") + tr("Cannot save: %1").arg(problem_));
        return false;
    }
    savedPath_ = path;
    return true;
}

}  // namespace wltcl::ui
