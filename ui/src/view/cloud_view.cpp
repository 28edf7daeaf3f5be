#include "wltcl/ui/view/cloud_view.h"

#include <QGuiApplication>
#include <QLabel>
#include <QVBoxLayout>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkProp.h>
#include <vtkRenderer.h>

#include "wltcl/ui/view/cloud_actor.h"
#include "wltcl/ui/view/result_actors.h"
#include "wltcl/ui/view/vtk_bridge_widget.h"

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
    for (const auto& actor : resultActors_) renderer_->RemoveViewProp(actor);
    resultActors_ = makeResultActors(result);
    for (const auto& actor : resultActors_) renderer_->AddViewProp(actor);
    bridge_->update();
}

void CloudView::showCloud(const core::Cloud& cloud) {
    if (!bridge_) return;
    for (const auto& actor : resultActors_) renderer_->RemoveViewProp(actor);
    resultActors_.clear();
    if (cloudActor_) renderer_->RemoveActor(cloudActor_);
    cloudActor_ = makeHeightColouredCloudActor(cloud);
    renderer_->AddActor(cloudActor_);
    resetCamera();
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

QImage CloudView::grabFrame() {
    if (!bridge_) return {};
    return bridge_->grabFramebuffer();
}

}  // namespace wltcl::ui
