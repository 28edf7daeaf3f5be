#pragma once

#include <QImage>
#include <QWidget>
#include <vtkSmartPointer.h>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/core/world_frame/selection_region.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/ui/view/cloud_colouring.h"

#include <Eigen/Core>
#include <QRect>

#include <vector>

class QLabel;
class QRubberBand;
class vtkActor;
class vtkProp;
class vtkRenderer;
class vtkScalarBarActor;
class vtkAxesActor;

namespace wltcl::ui {

class VtkBridgeWidget;

// The 3-D view of the main window. Renders through VtkBridgeWidget when OpenGL is available;
// on platforms without it (Qt's offscreen platform, for headless runs) it shows a placeholder
// and everything else of the application keeps working.
class CloudView : public QWidget {
    Q_OBJECT
public:
    explicit CloudView(QWidget* parent = nullptr);
    ~CloudView() override;

    // False when the placeholder stands in for the 3-D view.
    bool isRendering() const { return bridge_ != nullptr; }

    // Shows the cloud in the current colouring, replacing any previous one and any result, and
    // frames the camera.
    void showCloud(const core::Cloud& cloud);
    // Height, intensity (automatic or fixed range) or plane segment (the planes of the last
    // result); a colour bar shows the scale of the first two.
    void setColouring(const CloudColouring& colouring);
    const CloudColouring& colouring() const { return colouring_; }
    // The range the colours span now, for the colour bar and tests.
    std::pair<double, double> colourRange() const { return {colourLow_, colourHigh_}; }

    // Level of detail: clouds above this many points are drawn thinned while the camera moves.
    static constexpr std::size_t kLevelOfDetailPoints = 500'000;
    static constexpr std::size_t kMovingPoints = 150'000;  // drawn while moving (docs/benchmarks.md)
    void setInteracting(bool interacting);
    std::size_t displayedPointCount() const;
    // Draws the located compartment over the cloud, replacing an earlier result.
    void showResult(const core::LocatorResult& result);
    void resetCamera();

    enum class CameraPreset { Top, Side, Front, Iso };
    // Looks at the whole scene from above, from the vehicle's side (-y), from the front (+x) or
    // obliquely, z up on screen except from above.
    void setCameraPreset(CameraPreset preset);
    // Size of the cloud's points on screen, in pixels (1..10).
    void setPointSize(float pixels);
    float pointSize() const { return pointSize_; }

    // The camera's world-to-clip matrix (VTK's composite projection for the view's aspect).
    Eigen::Matrix4d viewProjection() const;
    // Where the camera is and where it looks (unit vector), in the scene's frame.
    std::pair<Eigen::Vector3d, Eigen::Vector3d> cameraRay() const;
    // The selection frustum of a rubber band drawn in widget pixels (for picking reflectors).
    core::SelectionRegion selectionFrustum(const QRect& widgetRectangle) const;

    // The current frame as the user sees it; a null image when not rendering.
    QImage grabFrame();

    // While on, a left-button drag draws a rubber band instead of turning the camera, and
    // rubberBandDrawn reports it in widget pixels.
    void setRubberBandSelection(bool enabled) { rubberBandSelection_ = enabled; }
    // Highlighted points (magenta) and markers (yellow spheres) over the cloud, for the site
    // set-up; an empty list removes them.
    void showHighlight(const std::vector<Eigen::Vector3d>& points);
    void showMarkers(const std::vector<Eigen::Vector3d>& points);
    // A closed green outline (the parking area); an empty list removes it.
    void showOutline(const std::vector<Eigen::Vector3d>& corners);
    // The site in the world frame: the parking area outlined on the ground, the reflector centres
    // and the world axes (X red, Y green, Z blue, 1 m) at P1.
    void showSite(const core::Site& site);
    // The widget that receives the mouse (the render surface), for tests that drag on it.
    QWidget* interactionSurface() const;

    static bool platformSupportsOpenGl();

signals:
    void rubberBandDrawn(const QRect& widgetRectangle);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    VtkBridgeWidget* bridge_ = nullptr;
    QLabel* placeholder_ = nullptr;
    vtkSmartPointer<vtkRenderer> renderer_;
    void rebuildCloudActors();

    vtkSmartPointer<vtkActor> cloudActor_, thinnedActor_;
    vtkSmartPointer<vtkScalarBarActor> colourBar_;
    vtkSmartPointer<vtkAxesActor> axes_;
    core::Cloud cloud_;
    std::vector<int> planeLabels_;
    CloudColouring colouring_;
    double colourLow_ = 0.0, colourHigh_ = 1.0;
    bool interacting_ = false;
    std::vector<vtkSmartPointer<vtkProp>> resultActors_;
    vtkSmartPointer<vtkActor> highlightActor_, markerActor_, outlineActor_;
    QRubberBand* rubberBand_ = nullptr;
    QPoint bandOrigin_;
    bool rubberBandSelection_ = false, dragging_ = false;
    CameraPreset preset_ = CameraPreset::Iso;
    float pointSize_ = 2.0f;
};

}  // namespace wltcl::ui
