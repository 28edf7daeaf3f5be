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

// A flat sheet whose left half returns weakly and right half strongly.
wltcl::core::Cloud twoToneSheet(std::size_t rows = 100) {
    wltcl::core::Cloud cloud;
    for (std::size_t i = 0; i < 200; ++i)
        for (std::size_t j = 0; j < rows; ++j) {
            wltcl::core::Point point;
            point.x = 0.05f * i;
            point.y = 0.025f * static_cast<float>(j) * (100.0f / rows);
            point.z = 1.0f;
            point.intensity = i < 100 ? 10.0f : 250.0f;
            cloud.push_back(point);
        }
    return cloud;
}

int countReddish(const QImage& image, int fromX = 0) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = fromX; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() > 150 && c.red() > c.blue() + 80 && c.green() < 120) ++count;
        }
    return count;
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

    // A flat sheet is one colour by height, but shows its two materials by intensity, with the
    // colour bar beside it.
    void intensityColouringShowsWhatHeightCannot() {
        CloudView view;
        view.resize(500, 300);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.setCameraPreset(CloudView::CameraPreset::Top);
        view.showCloud(twoToneSheet());
        const int redByHeight = countReddish(view.grabFrame());
        wltcl::ui::CloudColouring colouring;
        colouring.mode = wltcl::ui::CloudColouring::Mode::Intensity;
        colouring.automaticRange = false;
        colouring.low = 0.0;
        colouring.high = 255.0;
        view.setColouring(colouring);
        const QImage byIntensity = view.grabFrame();
        if (qEnvironmentVariableIsSet("WLTCL_SAVE_FRAMES")) byIntensity.save(QStringLiteral("/tmp/intensity_frame.png"));
        QVERIFY2(countReddish(byIntensity) > redByHeight + 2000,
                 qPrintable(QStringLiteral("%1 vs %2").arg(countReddish(byIntensity)).arg(redByHeight)));
        QCOMPARE(view.colourRange(), std::make_pair(0.0, 255.0));
        colouring.automaticRange = true;
        view.setColouring(colouring);
        QCOMPARE(view.colourRange(), std::make_pair(10.0, 250.0));  // the 2nd and 98th percentiles
        // The colour bar stands at the right edge, red at its top.
        QVERIFY(countReddish(view.grabFrame(), 450) > 20);
        colouring.mode = wltcl::ui::CloudColouring::Mode::Plane;  // no planes yet: all grey, no bar
        view.setColouring(colouring);
        QCOMPARE(countReddish(view.grabFrame()), 0);
    }

    // Big clouds are drawn thinned while the camera moves and in full when it stops.
    void largeCloudsAreThinnedOnlyWhileMoving() {
        CloudView view;
        view.resize(300, 200);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        const auto cloud = twoToneSheet(3500);  // 700 000 points
        view.showCloud(cloud);
        QCOMPARE(view.displayedPointCount(), cloud.size());
        view.setInteracting(true);
        QVERIFY(view.displayedPointCount() <= CloudView::kMovingPoints);
        QVERIFY(view.displayedPointCount() > CloudView::kMovingPoints / 2);
        view.setInteracting(false);
        QCOMPARE(view.displayedPointCount(), cloud.size());
        // A drag on the view is an interaction: afterwards every point is back.
        QWidget* surface = view.interactionSurface();
        QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, QPoint(100, 100));
        QTest::mouseMove(surface, QPoint(140, 110));
        QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, QPoint(140, 110));
        QCOMPARE(view.displayedPointCount(), cloud.size());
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
