#pragma once

#include <QDialog>

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/world_frame/reflector_fit.h"
#include "wltcl/core/world_frame/site_setup.h"

class QButtonGroup;
class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;

namespace wltcl::ui {

class CloudView;
class DeviceSession;
class QtProgress;
class IntensityHistogram;

// The commissioning engineer's site set-up: the scene sweep of the bay (platform frame, shown
// with the rotation axis up), a rubber band dragged around each board assigns it to P1..P4, the
// board's points light up, its fitted centre and residual appear at once, an intensity slider
// with a live histogram overrides the automatic threshold, and once four boards fit, the world
// frame and parking area are checked and Save writes the site file atomically. All geometry is
// wltcl_core's (fitReflector, setUpSite, the selection frustum from the camera).
class SiteSetupDialog : public QDialog {
    Q_OBJECT
public:
    // `platformScene` is a sweep of the bay in the platform frame; it may be empty (then Open).
    // With `devices`, the boards can be swept in detail from the dialog.
    explicit SiteSetupDialog(const core::Cloud& platformScene, QWidget* parent = nullptr, DeviceSession* devices = nullptr);

    CloudView* view() const { return view_; }
    // Which board the next rubber band goes to (0..3 for P1..P4).
    void setCurrentBoard(int board);
    int currentBoard() const;
    // What a rubber band does: the frustum of the rectangle becomes the board's region.
    void selectRegion(const QRect& widgetRectangle);
    // The same for a region in the view frame (tests, or a box typed in).
    void assignRegion(int board, const core::SelectionRegion& viewRegion);
    bool openScene(const QString& path);

    const std::optional<core::ReflectorFit>& fit(int board) const { return fits_.at(static_cast<std::size_t>(board)); }
    QString boardStatus(int board) const;
    // The site once all four boards fit and the frame is sound.
    const std::optional<core::SiteSetupResult>& result() const { return result_; }
    QString frameSummary() const;
    bool saveTo(const QString& path);
    QString savedPath() const { return savedPath_; }

    // The boxes (platform frame) the board detail sweep covers: 0.6 m around each selected board,
    // its fitted centre or, when it did not fit, its bright points.
    std::vector<Eigen::AlignedBox3d> detailBoxes() const;
    // Starts the board detail sweep on the devices; its cloud is added with addSweep.
    bool sweepBoardsInDetail();
    // Accumulates another sweep of the bay (platform frame) and fits every board again.
    void addSweep(const core::Cloud& platformCloud);

    // Rubber bands reach only this far from the camera (metres); 0 for no limit.
    void setDepthLimit(double metres);
    // Board points' intensity threshold; 0 lets each board's histogram decide (Otsu).
    void setIntensityThreshold(int rssi);

private:
    QWidget* boardPanel();
    void showScene();
    void refit(int board);
    void refitAll();
    void rebuildSite();
    void updateDetailButton();
    void showBoard(int board);
    void chooseSaveFile();
    void chooseSceneFile();

    core::Cloud viewScene_;  // the scene turned z-up
    CloudView* view_ = nullptr;
    QButtonGroup* boards_ = nullptr;
    QTableWidget* table_ = nullptr;
    IntensityHistogram* histogram_ = nullptr;
    QSlider* threshold_ = nullptr;
    QLabel* thresholdLabel_ = nullptr;
    QLabel* frame_ = nullptr;
    QDoubleSpinBox *cropLowest_ = nullptr, *cropHighest_ = nullptr, *depth_ = nullptr;
    QCheckBox* limitDepth_ = nullptr;
    QPushButton* save_ = nullptr;
    QPushButton* detail_ = nullptr;
    DeviceSession* devices_ = nullptr;
    QtProgress* detailProgress_ = nullptr;
    std::array<std::optional<core::SelectionRegion>, 4> regions_;
    std::array<std::optional<core::ReflectorFit>, 4> fits_;
    std::array<QString, 4> problems_;
    std::optional<core::SiteSetupResult> result_;
    QString frameProblem_, savedPath_;
};

}  // namespace wltcl::ui
