// Renders for real through the Qt6 bridge widget (under Xvfb with Mesa) and checks the frame.
#include <QtTest>

#include <cmath>

#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/view/vtk_bridge_widget.h"

using wltcl::ui::CloudView;

namespace {

wltcl::core::Cloud boxSurface() {
    wltcl::core::Cloud cloud;
    for (int i = 0; i < 200; ++i)
        for (int j = 0; j < 100; ++j) {
            wltcl::core::Point point;
            point.x = 0.05f * i;
            point.y = 0.025f * j;
            point.z = 0.5f + 0.5f * std::sin(0.1f * i);
            point.intensity = 100.0f;
            cloud.push_back(point);
        }
    return cloud;
}

// Pixels that differ clearly from the view's dark background.
int countLitPixels(const QImage& image) {
    int lit = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor colour = image.pixelColor(x, y);
            if (colour.red() + colour.green() + colour.blue() > 200) ++lit;
        }
    return lit;
}

}  // namespace

class CloudViewRenderTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        if (!CloudView::platformSupportsOpenGl())
            QSKIP("no display with OpenGL (run under xvfb-run)");
    }

    void emptyViewIsBackgroundOnly() {
        CloudView view;
        view.resize(400, 300);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const QImage frame = view.grabFrame();
        QVERIFY(!frame.isNull());
        QCOMPARE(countLitPixels(frame), 0);
        QCOMPARE(frame.pixelColor(200, 150).alpha(), 255);
    }

    void cloudIsDrawnOpaque() {
        CloudView view;
        view.resize(400, 300);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.showCloud(boxSurface());
        const QImage frame = view.grabFrame();
        if (qEnvironmentVariableIsSet("WLTCL_SAVE_FRAMES")) frame.save(QStringLiteral("/tmp/cloud_frame.png"));
        QVERIFY(!frame.isNull());
        // 20 000 points spread over the framed view light a good part of it.
        QVERIFY2(countLitPixels(frame) > 2000, qPrintable(QString::number(countLitPixels(frame))));
        QCOMPARE(frame.pixelColor(5, 5).alpha(), 255);
    }

    // Reflector picking: the rubber band's frustum, computed from the camera alone, holds the
    // points drawn inside the rectangle.
    void rubberBandSelectsWhatIsDrawnInside() {
        CloudView view;
        view.resize(400, 300);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const auto cloud = boxSurface();
        view.showCloud(cloud);
        view.grabFrame();
        const auto all = view.selectionFrustum(QRect(0, 0, 400, 300));
        int inside = 0;
        for (const auto& p : cloud) inside += all.contains(Eigen::Vector3d(p.x, p.y, p.z));
        QCOMPARE(inside, static_cast<int>(cloud.size()));  // reset camera frames everything
        const auto left = view.selectionFrustum(QRect(0, 0, 200, 300));
        int leftInside = 0;
        for (const auto& p : cloud) leftInside += left.contains(Eigen::Vector3d(p.x, p.y, p.z));
        QVERIFY(leftInside > 0);
        QVERIFY(leftInside < static_cast<int>(cloud.size()));
    }
};

int main(int argc, char** argv) {
    wltcl::ui::VtkBridgeWidget::setDefaultSurfaceFormat();
    QApplication application(argc, argv);
    CloudViewRenderTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "cloud_view_render_test.moc"
