#include "wltcl/ui/view/cloud_view.h"

#include <QGuiApplication>

#include <algorithm>
#include <QLabel>
#include <QVBoxLayout>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkProp.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "wltcl/core/world_frame/screen_selection.h"
#include "wltcl/ui/view/cloud_actor.h"
#include "wltcl/ui/view/result_actors.h"
#include "wltcl/ui/view/vtk_bridge_widget.h"

#include <QMouseEvent>

#include <vtkCallbackCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkLookupTable.h>
#include <vtkAxesActor.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>

#include "wltcl/core/keypoints/plane_labels.h"
#include <QRubberBand>

namespace wltcl::ui {

bool CloudView::platformSupportsOpenGl() {
    const QString platform = QGuiApplication::platformName();
    return platform != QLatin1String("offscreen") && platform != QLatin1String("minimal");
}

CloudView::CloudView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    if (platformSupportsOpenGl()) {
        bridge_ = new VtkBridgeWidget(this);
        renderer_ = vtkSmartPointer<vtkRenderer>::New();
        renderer_->SetBackground(0.11, 0.12, 0.14);
        bridge_->renderWindow()->AddRenderer(renderer_);
        bridge_->installEventFilter(this);
        // Level of detail: thinned while the camera moves, every point when it stops.
        auto moving = vtkSmartPointer<vtkCallbackCommand>::New();
        moving->SetClientData(this);
        moving->SetCallback([](vtkObject*, unsigned long event, void* view, void*) {
            static_cast<CloudView*>(view)->setInteracting(event == vtkCommand::StartInteractionEvent);
        });
        bridge_->interactor()->AddObserver(vtkCommand::StartInteractionEvent, moving);
        bridge_->interactor()->AddObserver(vtkCommand::EndInteractionEvent, moving);
        layout->addWidget(bridge_);
    } else {
        placeholder_ = new QLabel(
            tr("3-D view unavailable: this display has no OpenGL.\n"
               "Scanning, locating and results work as usual."),
            this);
        placeholder_->setAlignment(Qt::AlignCenter);
        placeholder_->setObjectName(QStringLiteral("viewPlaceholder"));
        layout->addWidget(placeholder_);
    }
}

CloudView::~CloudView() = default;

void CloudView::showResult(const core::LocatorResult& result) {
    if (!bridge_) return;
    planeLabels_ = core::planeLabels(cloud_, result.planes);
    if (colouring_.mode == CloudColouring::Mode::Plane) rebuildCloudActors();
    for (const auto& actor : resultActors_) renderer_->RemoveViewProp(actor);
    resultActors_ = makeResultActors(result);
    for (const auto& actor : resultActors_) renderer_->AddViewProp(actor);
    bridge_->update();
}

void CloudView::showCloud(const core::Cloud& cloud) {
    if (!bridge_) return;
    for (const auto& actor : resultActors_) renderer_->RemoveViewProp(actor);
    resultActors_.clear();
    for (auto* overlay : {&highlightActor_, &markerActor_, &outlineActor_})
        if (*overlay) renderer_->RemoveViewProp(*overlay), *overlay = nullptr;
    if (axes_) axes_->SetVisibility(false);
    cloud_ = cloud;
    planeLabels_.clear();
    rebuildCloudActors();
    resetCamera();
}

void CloudView::setColouring(const CloudColouring& colouring) {
    colouring_ = colouring;
    if (!bridge_) return;
    rebuildCloudActors();
    bridge_->update();
}

void CloudView::rebuildCloudActors() {
    for (auto* actor : {&cloudActor_, &thinnedActor_})
        if (*actor) renderer_->RemoveActor(*actor), *actor = nullptr;
    CloudColouring colouring = colouring_;
    colouring.planeLabels = &planeLabels_;
    const ColouredCloud full = makeColouredCloud(cloud_, colouring, pointSize_);
    cloudActor_ = full.actor;
    colourLow_ = full.low;
    colourHigh_ = full.high;
    renderer_->AddActor(cloudActor_);
    if (cloud_.size() > kLevelOfDetailPoints) {
        thinnedActor_ = makeColouredCloud(cloud_, colouring, pointSize_, (cloud_.size() + kMovingPoints - 1) / kMovingPoints).actor;
        renderer_->AddActor(thinnedActor_);
    }
    setInteracting(interacting_);
    if (!colourBar_) {
        colourBar_ = vtkSmartPointer<vtkScalarBarActor>::New();
        colourBar_->SetNumberOfLabels(5);
        colourBar_->SetMaximumWidthInPixels(70);
        colourBar_->UnconstrainedFontSizeOn();  // labels at a readable size, not scaled to the bar
        colourBar_->GetLabelTextProperty()->SetFontSize(12);
        colourBar_->GetLabelTextProperty()->ItalicOff();
        colourBar_->GetTitleTextProperty()->SetFontSize(13);
        colourBar_->GetTitleTextProperty()->ItalicOff();
        colourBar_->SetPosition(0.9, 0.1);
        colourBar_->SetPosition2(0.08, 0.8);
        renderer_->AddViewProp(colourBar_);
    }
    const bool bar = full.colours && !cloud_.empty();
    colourBar_->SetVisibility(bar);
    if (bar) {
        colourBar_->SetLookupTable(full.colours);
        const bool intensity = colouring_.mode == CloudColouring::Mode::Intensity;
        colourBar_->SetTitle(intensity ? "RSSI" : "z (m)");
        colourBar_->SetLabelFormat(intensity ? "%.0f" : "%.1f");
    }
}

void CloudView::setInteracting(bool interacting) {
    interacting_ = interacting;
    if (!cloudActor_) return;
    const bool thin = interacting && thinnedActor_;
    cloudActor_->SetVisibility(!thin);
    if (thinnedActor_) thinnedActor_->SetVisibility(thin);
}

std::size_t CloudView::displayedPointCount() const {
    const vtkActor* shown = interacting_ && thinnedActor_ ? thinnedActor_.Get() : cloudActor_.Get();
    if (!shown) return 0;
    auto* data = vtkPolyData::SafeDownCast(const_cast<vtkActor*>(shown)->GetMapper()->GetInput());
    return data ? static_cast<std::size_t>(data->GetNumberOfPoints()) : 0;
}

void CloudView::resetCamera() { setCameraPreset(preset_); }

void CloudView::setCameraPreset(CameraPreset preset) {
    preset_ = preset;
    if (!bridge_) return;
    vtkCamera* camera = renderer_->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    switch (preset) {
        case CameraPreset::Top:
            camera->SetPosition(0.0, 0.0, 1.0);
            camera->SetViewUp(0.0, 1.0, 0.0);
            break;
        case CameraPreset::Side:
            camera->SetPosition(0.0, -1.0, 0.0);
            camera->SetViewUp(0.0, 0.0, 1.0);
            break;
        case CameraPreset::Front:
            camera->SetPosition(1.0, 0.0, 0.0);
            camera->SetViewUp(0.0, 0.0, 1.0);
            break;
        case CameraPreset::Iso:
            camera->SetPosition(-1.0, -1.5, 1.0);
            camera->SetViewUp(0.0, 0.0, 1.0);
            break;
    }
    renderer_->ResetCamera();
    bridge_->update();
}

void CloudView::setPointSize(float pixels) {
    pointSize_ = std::clamp(pixels, 1.0f, 10.0f);
    if (!bridge_ || !cloudActor_) return;
    cloudActor_->GetProperty()->SetPointSize(pointSize_);
    if (thinnedActor_) thinnedActor_->GetProperty()->SetPointSize(pointSize_);
    bridge_->update();
}

Eigen::Matrix4d CloudView::viewProjection() const {
    Eigen::Matrix4d result = Eigen::Matrix4d::Identity();
    if (!bridge_) return result;
    const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
    vtkMatrix4x4* m = renderer_->GetActiveCamera()->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) result(r, c) = m->GetElement(r, c);
    return result;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> CloudView::cameraRay() const {
    if (!bridge_) return {Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitZ()};
    vtkCamera* camera = renderer_->GetActiveCamera();
    Eigen::Vector3d eye, focus;
    camera->GetPosition(eye.data());
    camera->GetFocalPoint(focus.data());
    return {eye, (focus - eye).normalized()};
}

core::SelectionRegion CloudView::selectionFrustum(const QRect& rectangle) const {
    const double w = std::max(1, width()), h = std::max(1, height());
    core::ScreenRectangle screen;
    screen.left = 2.0 * rectangle.left() / w - 1.0;
    screen.right = 2.0 * (rectangle.right() + 1) / w - 1.0;
    screen.top = 1.0 - 2.0 * rectangle.top() / h;  // widget rows grow downwards
    screen.bottom = 1.0 - 2.0 * (rectangle.bottom() + 1) / h;
    return core::frustumFromScreen(viewProjection(), screen);
}

QWidget* CloudView::interactionSurface() const { return bridge_ ? static_cast<QWidget*>(bridge_) : placeholder_; }

bool CloudView::eventFilter(QObject* watched, QEvent* event) {
    if (watched != bridge_ || !rubberBandSelection_) return QWidget::eventFilter(watched, event);
    const auto* mouse = dynamic_cast<QMouseEvent*>(event);
    if (!mouse) return QWidget::eventFilter(watched, event);
    const QPoint at = mouse->position().toPoint();
    if (event->type() == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton) {
        if (!rubberBand_) rubberBand_ = new QRubberBand(QRubberBand::Rectangle, bridge_);
        bandOrigin_ = at;
        dragging_ = true;
        rubberBand_->setGeometry(QRect(at, QSize()));
        rubberBand_->show();
        return true;
    }
    if (event->type() == QEvent::MouseMove && dragging_) {
        rubberBand_->setGeometry(QRect(bandOrigin_, at).normalized());
        return true;
    }
    if (event->type() == QEvent::MouseButtonRelease && dragging_ && mouse->button() == Qt::LeftButton) {
        dragging_ = false;
        rubberBand_->hide();
        const QRect band = QRect(bandOrigin_, at).normalized();
        if (band.width() > 3 && band.height() > 3) emit rubberBandDrawn(band);
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

void CloudView::showHighlight(const std::vector<Eigen::Vector3d>& points) {
    if (!bridge_) return;
    if (highlightActor_) renderer_->RemoveViewProp(highlightActor_);
    highlightActor_ = points.empty() ? nullptr : makeSolidPointsActor(points, 1.0, 0.2, 0.9, pointSize_ + 3.0f, false);
    if (highlightActor_) renderer_->AddViewProp(highlightActor_);
    bridge_->update();
}

void CloudView::showMarkers(const std::vector<Eigen::Vector3d>& points) {
    if (!bridge_) return;
    if (markerActor_) renderer_->RemoveViewProp(markerActor_);
    markerActor_ = points.empty() ? nullptr : makeSolidPointsActor(points, 1.0, 0.85, 0.1, 14.0f, true);
    if (markerActor_) renderer_->AddViewProp(markerActor_);
    bridge_->update();
}

void CloudView::showOutline(const std::vector<Eigen::Vector3d>& corners) {
    if (!bridge_) return;
    if (outlineActor_) renderer_->RemoveViewProp(outlineActor_);
    outlineActor_ = corners.size() < 2 ? nullptr : makeOutlineActor(corners, 0.2, 0.9, 0.3);
    if (outlineActor_) renderer_->AddViewProp(outlineActor_);
    bridge_->update();
}

void CloudView::showSite(const core::Site& site) {
    if (!bridge_) return;
    const double length = site.parkingArea.length, width = site.parkingArea.width;
    showOutline({{0, 0, 0}, {length, 0, 0}, {length, width, 0}, {0, width, 0}});
    std::vector<Eigen::Vector3d> reflectors;
    for (const auto& centre : site.reflectorCentres) reflectors.push_back(site.worldFromPlatform * centre);
    showMarkers(reflectors);
    if (!axes_) {
        axes_ = vtkSmartPointer<vtkAxesActor>::New();
        axes_->SetTotalLength(1.0, 1.0, 1.0);
        axes_->SetAxisLabels(false);  // X red, Y green, Z blue (user guide)
        renderer_->AddViewProp(axes_);
    }
    axes_->SetVisibility(true);
    bridge_->update();
}

QImage CloudView::grabFrame() {
    if (!bridge_) return {};
    return bridge_->grabFramebuffer();
}

}  // namespace wltcl::ui
