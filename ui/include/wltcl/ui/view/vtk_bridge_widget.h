#pragma once

#include <QOpenGLWidget>
#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace wltcl::ui {

// Our Qt6 bridge to VTK: Debian 12's QVTKOpenGLNativeWidget is built for Qt5, so this
// QOpenGLWidget owns a vtkGenericOpenGLRenderWindow, lets VTK render into Qt's context and
// blits the result into the widget's framebuffer. Qt input events go to a
// vtkGenericRenderWindowInteractor.
class VtkBridgeWidget : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit VtkBridgeWidget(QWidget* parent = nullptr);
    ~VtkBridgeWidget() override;

    vtkGenericOpenGLRenderWindow* renderWindow() const;
    vtkGenericRenderWindowInteractor* interactor() const;

    // The default surface format VTK needs; call before QApplication is constructed.
    static void setDefaultSurfaceFormat();

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;

    void mousePressEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void onRenderWindowEvent(vtkObject* caller, unsigned long eventId, void* callData);
    void onRenderRequested(vtkObject* caller, unsigned long eventId, void* callData);
    void releaseGraphicsResources();
    void forwardMouse(QMouseEvent* event, unsigned long vtkEvent);
    void setEventPosition(const QPointF& logicalPosition, Qt::KeyboardModifiers modifiers,
                          int repeatCount = 0);

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> renderWindow_;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
    bool renderedInPaint_ = false;
};

}  // namespace wltcl::ui
