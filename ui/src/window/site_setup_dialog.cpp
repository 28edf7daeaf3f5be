#include "wltcl/ui/window/site_setup_dialog.h"

#include "wltcl/ui/jobs/qt_progress.h"
#include "wltcl/ui/window/device_session.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/geometry/cloud_transform.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/world_frame/screen_selection.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/window/intensity_histogram.h"

namespace wltcl::ui {
namespace {

QString metres(const Eigen::Vector3d& p) { return QStringLiteral("%1, %2, %3").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 3).arg(p.z(), 0, 'f', 3); }

}  // namespace

SiteSetupDialog::SiteSetupDialog(const core::Cloud& platformScene, QWidget* parent, DeviceSession* devices)
    : QDialog(parent), devices_(devices) {
    setWindowTitle(tr("Site set-up"));
    resize(1200, 720);
    auto* layout = new QHBoxLayout(this);
    view_ = new CloudView(this);
    view_->setRubberBandSelection(true);
    CloudColouring bright;  // the boards are the brightest things in the bay
    bright.mode = CloudColouring::Mode::Intensity;
    view_->setColouring(bright);
    connect(view_, &CloudView::rubberBandDrawn, this, &SiteSetupDialog::selectRegion);
    layout->addWidget(view_, 3);
    layout->addWidget(boardPanel(), 1);
    viewScene_ = core::transformCloud(platformScene, core::zUpFromPlatform());
    showScene();
    if (devices_) {
        // Owned by the session: a sweep still running when the dialog closes reports to it.
        detailProgress_ = new QtProgress(devices_);
        connect(devices_, &DeviceSession::boardsSwept, this,
                [this](const std::shared_ptr<const core::Cloud>& cloud, const QString& summary) {
                    addSweep(*cloud);
                    frame_->setText(summary + QLatin1Char('\n') + frameSummary());
                });
        connect(devices_, &DeviceSession::boardSweepFailed, this,
                [this](const QString& reason) { frame_->setText(tr("Board detail sweep failed: %1").arg(reason)); });
        connect(devices_, &DeviceSession::readinessChanged, this, &SiteSetupDialog::updateDetailButton);
    }
}

std::vector<Eigen::AlignedBox3d> SiteSetupDialog::detailBoxes() const {
    constexpr double kReach = 0.6;
    const Eigen::Isometry3d platformFromView = core::zUpFromPlatform().inverse();
    std::vector<Eigen::AlignedBox3d> boxes;
    for (std::size_t b = 0; b < 4; ++b) {
        if (!regions_[b]) continue;
        std::optional<Eigen::Vector3d> centre;
        if (fits_[b]) centre = fits_[b]->centre;
        else {
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            std::size_t bright = 0;
            for (const std::size_t i : core::pointsInRegion(viewScene_, *regions_[b]))
                if (viewScene_[i].intensity >= 150.0f) {
                    sum += viewScene_[i].getVector3fMap().cast<double>();
                    ++bright;
                }
            if (bright > 0) centre = sum / static_cast<double>(bright);
        }
        if (!centre) continue;
        const Eigen::Vector3d platform = platformFromView * *centre;
        boxes.emplace_back(platform - Eigen::Vector3d::Constant(kReach), platform + Eigen::Vector3d::Constant(kReach));
    }
    return boxes;
}

// Only the button: a change of the devices' readiness needs no refit.
void SiteSetupDialog::updateDetailButton() {
    if (detail_) detail_->setEnabled(devices_ && !devices_->busy() && !detailBoxes().empty());
}

bool SiteSetupDialog::sweepBoardsInDetail() {
    if (!devices_) return false;
    detailProgress_->reset();
    const bool started = devices_->sweepBoardsInDetail(detailBoxes(), detailProgress_);
    if (started) frame_->setText(tr("Sweeping the boards in detail..."));
    return started;
}

void SiteSetupDialog::addSweep(const core::Cloud& platformCloud) {
    viewScene_ += core::transformCloud(platformCloud, core::zUpFromPlatform());
    view_->showCloud(viewScene_);  // the boards stay selected
    refitAll();
}

QWidget* SiteSetupDialog::boardPanel() {
    auto* panel = new QWidget(this);
    auto* column = new QVBoxLayout(panel);
    auto* help = new QLabel(tr("Choose a board, then drag a rectangle around it in the view. P1 is the origin, "
                               "P2 lies along the parking area's length, P3 at the far corner, P4 along its width."));
    help->setWordWrap(true);
    column->addWidget(help);
    boards_ = new QButtonGroup(this);
    const char* names[] = {QT_TR_NOOP("P1 (origin)"), QT_TR_NOOP("P2 (along the length)"), QT_TR_NOOP("P3 (far corner)"),
                           QT_TR_NOOP("P4 (along the width)")};
    for (int b = 0; b < 4; ++b) {
        auto* button = new QRadioButton(tr(names[b]));
        boards_->addButton(button, b);
        column->addWidget(button);
    }
    boards_->button(0)->setChecked(true);
    connect(boards_, &QButtonGroup::idClicked, this, &SiteSetupDialog::showBoard);
    table_ = new QTableWidget(4, 5, panel);
    table_->setHorizontalHeaderLabels({tr("Points"), tr("Centre (m)"), tr("σ (mm)"), tr("Residual (mm)"), tr("Status")});
    table_->horizontalHeaderItem(2)->setToolTip(
        tr("How sure the board's centre is: the RMS of its error from the fit. Above 10 mm, sweep the board in detail "
           "or move it nearer the scanner."));
    table_->setVerticalHeaderLabels({QStringLiteral("P1"), QStringLiteral("P2"), QStringLiteral("P3"), QStringLiteral("P4")});
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    column->addWidget(table_);
    histogram_ = new IntensityHistogram(panel);
    column->addWidget(histogram_);
    auto* form = new QFormLayout;
    threshold_ = new QSlider(Qt::Horizontal);
    threshold_->setRange(0, 255);
    thresholdLabel_ = new QLabel(tr("automatic"));
    connect(threshold_, &QSlider::valueChanged, this, [this](int value) {
        thresholdLabel_->setText(value == 0 ? tr("automatic") : QString::number(value));
    });
    connect(threshold_, &QSlider::sliderReleased, this, [this] { refitAll(); });
    auto* thresholdRow = new QHBoxLayout;
    thresholdRow->addWidget(threshold_);
    thresholdRow->addWidget(thresholdLabel_);
    form->addRow(tr("Board intensity threshold"), thresholdRow);
    limitDepth_ = new QCheckBox(tr("Limit the selection's depth to"));
    depth_ = new QDoubleSpinBox;
    depth_->setRange(0.5, 100.0);
    depth_->setValue(20.0);
    depth_->setSuffix(tr(" m from the camera"));
    depth_->setEnabled(false);
    connect(limitDepth_, &QCheckBox::toggled, depth_, &QWidget::setEnabled);
    form->addRow(limitDepth_, depth_);
    cropLowest_ = new QDoubleSpinBox;
    cropLowest_->setRange(0.0, 2.0);
    cropLowest_->setValue(0.3);
    cropLowest_->setSuffix(QStringLiteral(" m"));
    cropHighest_ = new QDoubleSpinBox;
    cropHighest_->setRange(0.5, 6.0);
    cropHighest_->setValue(4.0);
    cropHighest_->setSuffix(QStringLiteral(" m"));
    for (QDoubleSpinBox* box : {cropLowest_, cropHighest_}) connect(box, &QDoubleSpinBox::editingFinished, this, &SiteSetupDialog::rebuildSite);
    form->addRow(tr("Crop floor above the ground"), cropLowest_);
    form->addRow(tr("Crop ceiling"), cropHighest_);
    column->addLayout(form);
    frame_ = new QLabel;
    frame_->setWordWrap(true);
    column->addWidget(frame_);
    auto* buttons = new QHBoxLayout;
    auto* open = new QPushButton(tr("Open scene..."));
    connect(open, &QPushButton::clicked, this, &SiteSetupDialog::chooseSceneFile);
    detail_ = new QPushButton(tr("Sweep boards in detail"));
    detail_->setToolTip(tr("Sweep slowly, with the LiDAR at its finest resolution, across the selected boards only, "
                           "and add the points: for far or sparse boards"));
    connect(detail_, &QPushButton::clicked, this, &SiteSetupDialog::sweepBoardsInDetail);
    buttons->addWidget(detail_);
    save_ = new QPushButton(tr("Save site..."));
    connect(save_, &QPushButton::clicked, this, &SiteSetupDialog::chooseSaveFile);
    auto* close = new QPushButton(tr("Close"));
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    buttons->addWidget(open);
    buttons->addWidget(save_);
    buttons->addWidget(close);
    column->addLayout(buttons);
    for (int b = 0; b < 4; ++b) showBoard(b);
    showBoard(0);
    rebuildSite();
    return panel;
}

void SiteSetupDialog::showScene() {
    view_->showCloud(viewScene_);
    view_->setCameraPreset(CloudView::CameraPreset::Top);
    regions_ = {};
    fits_ = {};
    problems_ = {};
    for (int b = 0; b < 4; ++b) showBoard(b);
    rebuildSite();
}

bool SiteSetupDialog::openScene(const QString& path) {
    try {
        viewScene_ = core::transformCloud(*core::loadCloud(path.toStdString()).cloud, core::zUpFromPlatform());
    } catch (const core::InputError& error) {
        frame_->setText(QString::fromUtf8(error.what()));
        return false;
    }
    showScene();
    return true;
}

void SiteSetupDialog::chooseSceneFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Scene sweep of the bay"), {}, tr("Point clouds (*.pcd *.ply)"));
    if (!path.isEmpty()) openScene(path);
}

void SiteSetupDialog::setCurrentBoard(int board) {
    boards_->button(board)->setChecked(true);
    showBoard(board);
}

int SiteSetupDialog::currentBoard() const { return boards_->checkedId(); }

void SiteSetupDialog::selectRegion(const QRect& widgetRectangle) {
    core::SelectionRegion region = view_->selectionFrustum(widgetRectangle);
    if (limitDepth_->isChecked()) {
        const auto [eye, direction] = view_->cameraRay();
        region = core::limitDepth(region, eye, direction, depth_->value());
    }
    assignRegion(currentBoard(), region);
    // The next board, so four drags in a row set up the site.
    if (currentBoard() < 3 && fits_[static_cast<std::size_t>(currentBoard())]) setCurrentBoard(currentBoard() + 1);
}

void SiteSetupDialog::assignRegion(int board, const core::SelectionRegion& viewRegion) {
    regions_.at(static_cast<std::size_t>(board)) = viewRegion;
    refit(board);
    showBoard(board);
    rebuildSite();
}

void SiteSetupDialog::setDepthLimit(double metres) {
    limitDepth_->setChecked(metres > 0.0);
    if (metres > 0.0) depth_->setValue(metres);
}

void SiteSetupDialog::setIntensityThreshold(int rssi) {
    threshold_->setValue(rssi);
    refitAll();
}

void SiteSetupDialog::refit(int board) {
    const auto b = static_cast<std::size_t>(board);
    fits_[b].reset();
    problems_[b].clear();
    if (!regions_[b]) return;
    core::ReflectorFitSettings settings;
    settings.intensityThreshold = threshold_->value();
    try {
        fits_[b] = core::fitReflector(viewScene_, *regions_[b], settings, "P" + std::to_string(board + 1));
    } catch (const core::InputError& error) {
        problems_[b] = QString::fromUtf8(error.what());
    }
}

void SiteSetupDialog::refitAll() {
    for (int b = 0; b < 4; ++b) refit(b);
    for (int b = 0; b < 4; ++b) showBoard(b);
    showBoard(currentBoard());
    rebuildSite();
}

QString SiteSetupDialog::boardStatus(int board) const {
    const auto b = static_cast<std::size_t>(board);
    if (!regions_[b]) return tr("not selected");
    if (!fits_[b]) return problems_[b];
    if (fits_[b]->warnings.empty()) return tr("fitted");
    QStringList warnings;
    for (const auto& warning : fits_[b]->warnings) warnings << QString::fromStdString(warning);
    return warnings.join(QStringLiteral("; "));
}

void SiteSetupDialog::showBoard(int board) {
    const auto b = static_cast<std::size_t>(board);
    const auto& fit = fits_[b];
    const auto item = [](const QString& text) { return new QTableWidgetItem(text); };
    table_->setItem(board, 0, item(fit ? QString::number(fit->pointCount) : QStringLiteral("—")));
    table_->setItem(board, 1, item(fit ? metres(fit->centre) : QStringLiteral("—")));
    table_->setItem(board, 2, item(fit ? QString::number(fit->uncertainty * 1000.0, 'f', 1) : QStringLiteral("—")));
    table_->setItem(board, 3, item(fit ? QString::number(fit->residual * 1000.0, 'f', 1) : QStringLiteral("—")));
    table_->setItem(board, 4, item(boardStatus(board)));
    table_->item(board, 4)->setToolTip(boardStatus(board));
    if (board != currentBoard()) return;
    std::vector<float> intensities;
    std::vector<Eigen::Vector3d> bright;
    if (regions_[b]) {
        const double threshold = fit ? fit->threshold : 0.0;
        for (const std::size_t i : core::pointsInRegion(viewScene_, *regions_[b])) {
            const auto& p = viewScene_[i];
            intensities.push_back(p.intensity);
            if (p.intensity >= threshold) bright.push_back(p.getVector3fMap().cast<double>());
        }
    }
    histogram_->setIntensities(intensities);
    histogram_->setThreshold(fit ? fit->threshold : 0.0);
    view_->showHighlight(bright);
}

void SiteSetupDialog::rebuildSite() {
    result_.reset();
    frameProblem_.clear();
    std::vector<Eigen::Vector3d> centres;
    for (const auto& fit : fits_)
        if (fit) centres.push_back(fit->centre);
    view_->showMarkers(centres);
    const bool allFitted = std::all_of(fits_.begin(), fits_.end(), [](const auto& f) { return f.has_value(); });
    if (allFitted) {
        core::SiteSetupRequest request;
        for (std::size_t b = 0; b < 4; ++b) request.boards[b] = *regions_[b];
        request.fit.intensityThreshold = threshold_->value();
        request.cropLowest = cropLowest_->value();
        request.cropHighest = cropHighest_->value();
        try {
            result_ = core::setUpSite(viewScene_, request, core::zUpFromPlatform());
        } catch (const core::InputError& error) {
            frameProblem_ = QString::fromUtf8(error.what());
        }
    }
    view_->showOutline(result_ ? centres : std::vector<Eigen::Vector3d>{});
    save_->setEnabled(result_.has_value());
    save_->setToolTip(result_ ? tr("Write the site file") : tr("All four boards must fit first"));
    updateDetailButton();
    frame_->setText(frameSummary());
}

QString SiteSetupDialog::frameSummary() const {
    if (!frameProblem_.isEmpty()) return frameProblem_;
    if (!result_) return tr("Select all four boards to build the world frame.");
    const core::WorldFrame& f = result_->frame;
    QString text = tr("Parking area %1 x %2 m; diagonals %3 / %4 m; corner angles %5°, %6°, %7°, %8°; boards off their plane by %9 mm (RMS).")
                       .arg(f.parkingLength, 0, 'f', 3)
                       .arg(f.parkingWidth, 0, 'f', 3)
                       .arg(f.diagonals[0], 0, 'f', 3)
                       .arg(f.diagonals[1], 0, 'f', 3)
                       .arg(f.cornerAngles[0], 0, 'f', 1)
                       .arg(f.cornerAngles[1], 0, 'f', 1)
                       .arg(f.cornerAngles[2], 0, 'f', 1)
                       .arg(f.cornerAngles[3], 0, 'f', 1)
                       .arg(f.planarityRms * 1000.0, 0, 'f', 1);
    text += QLatin1Char(' ') + tr("The diagonals differ by %1 mm; the boards' σ and the layout allow %2 mm.")
                                   .arg(f.diagonalDifference * 1000.0, 0, 'f', 1)
                                   .arg(f.diagonalAllowance * 1000.0, 0, 'f', 1);
    for (const auto& warning : result_->site.warnings) text += QStringLiteral("\n⚠ ") + QString::fromStdString(warning);
    return text;
}

bool SiteSetupDialog::saveTo(const QString& path) {
    if (!result_) return false;
    try {
        core::Site site = result_->site;
        site.created = core::utcNow();
        core::saveSite(site, path.toStdString());
    } catch (const core::InputError& error) {
        frame_->setText(QString::fromUtf8(error.what()));
        return false;
    }
    savedPath_ = path;
    return true;
}

void SiteSetupDialog::chooseSaveFile() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save site"), QStringLiteral("site.json"), tr("Site files (*.json)"));
    if (!path.isEmpty() && saveTo(path)) accept();
}

}  // namespace wltcl::ui
