// The shift operator's path in the GUI: open a truck cloud, Locate truck, read the corners.
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include <random>

#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/simulation/truck_scene.h"
#include "wltcl/ui/history/history_dock.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/view/vtk_bridge_widget.h"
#include "wltcl/ui/window/main_window.h"
#include "wltcl/ui/window/result_dock.h"

using wltcl::ui::MainWindow;

namespace {

QString writeTruck(const QTemporaryDir& folder) {
    std::mt19937_64 random(5011);
    const wltcl::core::YardSettings yard;
    const auto scene = wltcl::core::makeTruckScene(wltcl::core::SizeClass::Medium, wltcl::core::BodyType::Fence, yard, random);
    const QString path = folder.filePath(QStringLiteral("truck.pcd"));
    wltcl::core::saveCloud(wltcl::core::scanVehicle(scene, wltcl::core::ScanVariant::Standard, yard, {}, 5011),
                           path.toStdString());
    return path;
}

// Pixels of the key points' yellow.
int countYellow(const QImage& image) {
    int count = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.red() > 200 && c.green() > 170 && c.blue() < 90) ++count;
        }
    return count;
}

}  // namespace

class LocateTest : public QObject {
    Q_OBJECT
private slots:
    void locateIsDisabledUntilACloudIsOpen() {
        MainWindow window;
        QVERIFY(!window.locateAction()->isEnabled());
        QVERIFY(window.locateAction()->toolTip().contains(QStringLiteral("Open a vehicle cloud")));
    }

    void locateTruckFillsTheResultDockWithEightCorners() {
        QTemporaryDir folder;
        MainWindow window;
        window.show();
        QVERIFY(window.openCloudFile(writeTruck(folder)));
        QVERIFY(window.locateAction()->isEnabled());
        QSignalSpy finished(&window, &MainWindow::locateFinished);
        window.locateAction()->trigger();
        QVERIFY(window.isLocating() || finished.count() == 1);
        QVERIFY(finished.wait(30000) || finished.count() == 1);
        QCOMPARE(finished.first().first().toBool(), true);
        QTableWidget* table = window.resultDock()->cornerTable();
        QCOMPARE(table->rowCount(), 8);
        QCOMPARE(table->item(0, 0)->text(), QStringLiteral("front-left-bottom"));
        bool ok = false;
        table->item(0, 3)->text().toDouble(&ok);
        QVERIFY(ok);
        QVERIFY(window.resultDock()->cornersAsText().count(QLatin1Char('\n')) == 8);
        QVERIFY(window.statusBar()->currentMessage().startsWith(QStringLiteral("Located in")));
        QVERIFY(window.historyDock()->table()->rowCount() >= 1);
        QCOMPARE(window.historyDock()->table()->item(0, 1)->text(), QStringLiteral("located"));
        const QString exported = folder.filePath(QStringLiteral("result.json"));
        QVERIFY(window.resultDock()->exportJson(exported));
        QVERIFY(QFile::exists(exported));

        if (window.cloudView()->isRendering()) {
            window.cloudView()->setCameraPreset(wltcl::ui::CloudView::CameraPreset::Top);
            QVERIFY2(countYellow(window.cloudView()->grabFrame()) > 20, "the key points are not drawn");
        }
    }

    void cancelStopsARunningLocate() {
        QTemporaryDir folder;
        MainWindow window;
        QVERIFY(window.openCloudFile(writeTruck(folder)));
        QSignalSpy finished(&window, &MainWindow::locateFinished);
        window.locateTruck();
        window.cancelLocate();
        QVERIFY(finished.wait(30000) || finished.count() == 1);
        QCOMPARE(finished.first().first().toBool(), false);
        QCOMPARE(window.statusBar()->currentMessage(), QStringLiteral("Locate cancelled"));
        QVERIFY(window.locateAction()->isEnabled());
    }
};

int main(int argc, char** argv) {
    wltcl::ui::VtkBridgeWidget::setDefaultSurfaceFormat();
    QStandardPaths::setTestModeEnabled(true);  // history goes to a test location
    QApplication application(argc, argv);
    LocateTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "locate_test.moc"
