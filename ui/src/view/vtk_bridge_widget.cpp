// GLEW (through VTK) must be included before any Qt OpenGL header (../shared/docs/qt6-vtk.md).
// Qt then warns that its GL function wrappers and GLEW do not mix; we only use Qt's wrappers for
// the final blit, through QOpenGLExtraFunctions, so the warning does not apply (ui/CMakeLists.txt
// turns it off for this file: GCC 12 ignores diagnostic pragmas for #warning, bug 53431).
#include <vtk_glew.h>
#include "wltcl/ui/view/vtk_bridge_widget.h"

#include <QEnterEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>

namespace wltcl::ui {
void VtkBridgeWidget::setDefaultSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setAlphaBufferSize(8);
    format.setDepthBufferSize(8);
    format.setStencilBufferSize(0);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    // VTK's own render framebuffer multisamples when asked; Qt's must not.
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
}

VtkBridgeWidget::VtkBridgeWidget(QWidget* parent)
    : QOpenGLWidget(parent),
      renderWindow_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(160, 120);

    renderWindow_->SetReadyForRendering(false);
    renderWindow_->SetFrameBlitModeToNoBlit();
    interactor_->SetRenderWindow(renderWindow_);
    auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
    interactor_->SetInteractorStyle(style);
    interactor_->Initialize();
    // Renders happen in paintGL; a render request from VTK only schedules one.
    interactor_->EnableRenderOff();

    renderWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkBridgeWidget::onRenderWindowEvent);
    renderWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkBridgeWidget::onRenderWindowEvent);
    renderWindow_->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkBridgeWidget::onRenderWindowEvent);
    interactor_->AddObserver(vtkCommand::RenderEvent, this, &VtkBridgeWidget::onRenderRequested);

}

VtkBridgeWidget::~VtkBridgeWidget() {
    releaseGraphicsResources();
    // QOpenGLWidget's destructor destroys the context after our members are gone.
    if (context()) disconnect(context(), nullptr, this, nullptr);
    renderWindow_->RemoveAllObservers();
    interactor_->RemoveAllObservers();
}

vtkGenericOpenGLRenderWindow* VtkBridgeWidget::renderWindow() const { return renderWindow_; }

vtkGenericRenderWindowInteractor* VtkBridgeWidget::interactor() const { return interactor_; }

void VtkBridgeWidget::releaseGraphicsResources() {
    if (!context()) return;
    makeCurrent();
    renderWindow_->Finalize();
    renderWindow_->SetReadyForRendering(false);
    doneCurrent();
}

void VtkBridgeWidget::onRenderWindowEvent(vtkObject*, unsigned long eventId, void* callData) {
    QOpenGLContext* own = context();
    switch (eventId) {
        case vtkCommand::WindowMakeCurrentEvent:
            // QOpenGLWidget::makeCurrent() would re-bind Qt's framebuffer in the middle of
            // VTK's framebuffer set-up and leave the view black.
            if (own && QOpenGLContext::currentContext() != own) own->makeCurrent(own->surface());
            break;
        case vtkCommand::WindowIsCurrentEvent: {
            auto* isCurrent = static_cast<bool*>(callData);
            QOpenGLContext* current = QOpenGLContext::currentContext();
            *isCurrent = own && current == own && current->surface() == own->surface();
            break;
        }
        case vtkCommand::WindowFrameEvent:
            if (!renderedInPaint_) update();
            break;
        default:
            break;
    }
}

void VtkBridgeWidget::onRenderRequested(vtkObject*, unsigned long, void*) { update(); }

void VtkBridgeWidget::initializeGL() {
    renderWindow_->SetReadyForRendering(true);
    renderWindow_->SetOwnContext(false);
    renderWindow_->SetForceMaximumHardwareLineWidth(1);
    renderWindow_->OpenGLInitContext();
    // A re-parented widget gets a new context; VTK must drop what it built in the old one.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
            &VtkBridgeWidget::releaseGraphicsResources, Qt::UniqueConnection);
}

void VtkBridgeWidget::resizeGL(int width, int height) {
    const double ratio = devicePixelRatioF();
    interactor_->UpdateSize(static_cast<int>(width * ratio), static_cast<int>(height * ratio));
}

void VtkBridgeWidget::paintGL() {
    if (!renderWindow_->GetReadyForRendering()) return;
    renderedInPaint_ = true;
    renderWindow_->Render();
    renderedInPaint_ = false;

    const double ratio = devicePixelRatioF();
    const int targetWidth = static_cast<int>(width() * ratio);
    const int targetHeight = static_cast<int>(height() * ratio);

    QOpenGLExtraFunctions* gl = context()->extraFunctions();
    gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    const GLenum colourAttachment = GL_COLOR_ATTACHMENT0;
    gl->glDrawBuffers(1, &colourAttachment);

    vtkOpenGLState* state = renderWindow_->GetState();
    const bool scissor = state->GetEnumState(GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);
    const int* source = renderWindow_->GetRenderFramebuffer()->GetLastSize();
    renderWindow_->BlitDisplayFramebuffer(0, 0, 0, source[0], source[1], 0, 0, targetWidth,
                                          targetHeight, GL_COLOR_BUFFER_BIT, GL_LINEAR);

    // Qt composes with the alpha channel; VTK leaves it below 1, which makes the view look
    // transparent and grabFramebuffer() return alpha 0.
    GLboolean mask[4];
    GLfloat clear[4];
    GLint viewport[4];
    gl->glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    gl->glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    gl->glGetIntegerv(GL_VIEWPORT, viewport);
    gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl->glViewport(0, 0, targetWidth, targetHeight);
    gl->glClear(GL_COLOR_BUFFER_BIT);
    gl->glColorMask(mask[0], mask[1], mask[2], mask[3]);
    gl->glClearColor(clear[0], clear[1], clear[2], clear[3]);
    gl->glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);

    if (scissor) state->vtkglEnable(GL_SCISSOR_TEST);
}

void VtkBridgeWidget::setEventPosition(const QPointF& logicalPosition,
                                       Qt::KeyboardModifiers modifiers, int repeatCount) {
    const double ratio = devicePixelRatioF();
    interactor_->SetEventInformationFlipY(static_cast<int>(logicalPosition.x() * ratio),
                                          static_cast<int>(logicalPosition.y() * ratio),
                                          (modifiers & Qt::ControlModifier) ? 1 : 0,
                                          (modifiers & Qt::ShiftModifier) ? 1 : 0, 0,
                                          repeatCount);
    interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkBridgeWidget::forwardMouse(QMouseEvent* event, unsigned long vtkEvent) {
    const bool doubleClick = event->type() == QEvent::MouseButtonDblClick;
    setEventPosition(event->position(), event->modifiers(), doubleClick ? 1 : 0);
    interactor_->InvokeEvent(vtkEvent, event);
}

void VtkBridgeWidget::mousePressEvent(QMouseEvent* event) {
    switch (event->button()) {
        case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonPressEvent); break;
        case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonPressEvent); break;
        case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonPressEvent); break;
        default: break;
    }
}

void VtkBridgeWidget::mouseDoubleClickEvent(QMouseEvent* event) { mousePressEvent(event); }

void VtkBridgeWidget::mouseReleaseEvent(QMouseEvent* event) {
    switch (event->button()) {
        case Qt::LeftButton: forwardMouse(event, vtkCommand::LeftButtonReleaseEvent); break;
        case Qt::MiddleButton: forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent); break;
        case Qt::RightButton: forwardMouse(event, vtkCommand::RightButtonReleaseEvent); break;
        default: break;
    }
}

void VtkBridgeWidget::mouseMoveEvent(QMouseEvent* event) {
    forwardMouse(event, vtkCommand::MouseMoveEvent);
}

void VtkBridgeWidget::wheelEvent(QWheelEvent* event) {
    setEventPosition(event->position(), event->modifiers());
    const int steps = event->angleDelta().y();
    if (steps > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
    if (steps < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
    event->accept();
}

void VtkBridgeWidget::keyPressEvent(QKeyEvent* event) {
    const QByteArray text = event->text().toLatin1();
    interactor_->SetKeyEventInformation((event->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                        (event->modifiers() & Qt::ShiftModifier) ? 1 : 0,
                                        text.isEmpty() ? '\0' : text.at(0),
                                        event->isAutoRepeat() ? 1 : 0);
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent, event);
    if (!text.isEmpty()) interactor_->InvokeEvent(vtkCommand::CharEvent, event);
}

void VtkBridgeWidget::keyReleaseEvent(QKeyEvent* event) {
    interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent, event);
}

void VtkBridgeWidget::enterEvent(QEnterEvent* event) {
    interactor_->InvokeEvent(vtkCommand::EnterEvent, event);
}

void VtkBridgeWidget::leaveEvent(QEvent* event) {
    interactor_->InvokeEvent(vtkCommand::LeaveEvent, event);
}

}  // namespace wltcl::ui
