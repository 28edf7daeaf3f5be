#include <QLabel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QStandardPaths>
#include <QtTest>

#include "wltcl/core/io/cloud_io.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/window/main_window.h"

using wltcl::ui::MainWindow;

class MainWindowTest : public QObject {
    Q_OBJECT
private slots:
    void offscreenShowsThePlaceholderInsteadOfThe3dView() {
        MainWindow window;
        window.show();
        QVERIFY(!window.cloudView()->isRendering());
        QVERIFY(window.cloudView()->findChild<QLabel*>(QStringLiteral("viewPlaceholder")));
    }

    void openingACloudReportsItsPointCount() {
        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("truck.pcd"));
        wltcl::core::Cloud cloud;
        for (int i = 0; i < 250; ++i) {
            wltcl::core::Point point;
            point.x = 0.01f * i;
            point.y = 0.0f;
            point.z = 1.0f;
            point.intensity = 1.0f;
            cloud.push_back(point);
        }
        wltcl::core::saveCloud(cloud, path.toStdString());

        MainWindow window;
        QSignalSpy loaded(&window, &MainWindow::cloudLoaded);
        QVERIFY(window.openCloudFile(path));
        QCOMPARE(loaded.count(), 1);
        QCOMPARE(loaded.first().first().toInt(), 250);
        QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("250 points")));
    }

    void aBrokenFileIsReportedAndTheWindowKeepsItsCloud() {
        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("broken.pcd"));
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("not a cloud");
        file.close();

        MainWindow window;
        QVERIFY(!window.openCloudFile(path));
        QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("broken.pcd")));
        QCOMPARE(window.cloud().size(), std::size_t{0});
    }
};

int main(int argc, char** argv) {
    QStandardPaths::setTestModeEnabled(true);  // history goes to a test location
    QApplication application(argc, argv);
    MainWindowTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "main_window_test.moc"
