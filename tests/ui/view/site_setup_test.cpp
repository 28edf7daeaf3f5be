// The commissioning engineer's site set-up, for real under Xvfb: rubber-band drags in the 3-D view
// around the four boards of a simulated bay give four fitted centres, the world frame, and a site
// file that matches the bay.
#include <QRadioButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <random>

#include "wltcl/core/simulation/loading_bay.h"
#include "wltcl/core/world_frame/screen_selection.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/core/world_frame/site_setup.h"
#include "wltcl/ui/view/cloud_view.h"
#include "wltcl/ui/view/vtk_bridge_widget.h"
#include "wltcl/hardware/simulation/simulated_devices.h"
#include "wltcl/ui/window/device_session.h"
#include "wltcl/ui/window/site_setup_dialog.h"

using wltcl::ui::SiteSetupDialog;

namespace {

struct Bay {
    wltcl::core::LoadingBay bay = wltcl::core::makeLoadingBay(31, std::nullopt);
    wltcl::core::Cloud scene;
    Bay() {
        wltcl::core::ScannerSettings fine = bay.scanner;
        fine.thetaStepDegrees = 0.1;
        fine.phiStepDegrees = 0.1;
        scene = wltcl::core::scanScene(bay.scene, fine, bay.platformFromWorld, 31);
    }
    Eigen::Vector3d boardInView(int board) const {
        return wltcl::core::zUpFromPlatform() * (bay.platformFromWorld * bay.scene.reflectorCentres[static_cast<std::size_t>(board)]);
    }
};

const Bay& bay() {
    static const Bay b;
    return b;
}

// Where a view-frame point appears in the view, in widget pixels.
QPoint pixelOf(const wltcl::ui::CloudView& view, const Eigen::Vector3d& point) {
    const Eigen::Vector4d ndc = wltcl::core::projectToScreen(view.viewProjection(), point);
    return {static_cast<int>((ndc.x() + 1.0) * 0.5 * view.width()), static_cast<int>((1.0 - ndc.y()) * 0.5 * view.height())};
}

void dragAround(QWidget* surface, const QPoint& centre, int half) {
    const QPoint from = centre - QPoint(half, half), to = centre + QPoint(half, half);
    QTest::mousePress(surface, Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(surface, (from + to) / 2);
    QTest::mouseMove(surface, to);
    QTest::mouseRelease(surface, Qt::LeftButton, Qt::NoModifier, to);
}

}  // namespace

class SiteSetupTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        if (!wltcl::ui::CloudView::platformSupportsOpenGl()) QSKIP("no display with OpenGL (run under xvfb-run)");
    }

    void fourRubberBandsAroundTheBoardsSetUpTheSite() {
        SiteSetupDialog dialog(bay().scene);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.view()->isRendering());
        QVERIFY(!dialog.result());
        for (int board = 0; board < 4; ++board) {
            QCOMPARE(dialog.currentBoard(), board);  // each fitted board moves on to the next
            dragAround(dialog.view()->interactionSurface(), pixelOf(*dialog.view(), bay().boardInView(board)), 18);
            QVERIFY2(dialog.fit(board).has_value(), qPrintable(dialog.boardStatus(board)));
            const double error = (dialog.fit(board)->centre - bay().boardInView(board)).norm();
            QVERIFY2(error < 0.03, qPrintable(QStringLiteral("P%1 off by %2 m").arg(board + 1).arg(error)));
        }
        QVERIFY2(dialog.result().has_value(), qPrintable(dialog.frameSummary()));
        QVERIFY(dialog.frameSummary().contains(QStringLiteral("Parking area")));

        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("site.json"));
        QVERIFY(dialog.saveTo(path));
        const wltcl::core::Site site = wltcl::core::loadSite(path.toStdString());
        QVERIFY(std::abs(site.parkingArea.length - bay().bay.yard.parkingLength) < 0.03);
        QVERIFY(std::abs(site.parkingArea.width - bay().bay.yard.parkingWidth) < 0.03);
        // The site maps the bay's true P3 (platform frame) to the far corner of the world frame.
        const Eigen::Vector3d p3 = site.worldFromPlatform * (bay().bay.platformFromWorld * bay().bay.scene.reflectorCentres[2]);
        QVERIFY((p3 - Eigen::Vector3d(bay().bay.yard.parkingLength, bay().bay.yard.parkingWidth, 0.0)).norm() < 0.05);
    }

    void theBoardDetailSweepAddsPointsToTheSelectedBoards() {
        wltcl::ui::DeviceSession devices;
        QString problem;
        QVERIFY2(devices.connectSimulated(1, &problem), qPrintable(problem));
        QTRY_VERIFY_WITH_TIMEOUT(devices.notReadyReason(false).isEmpty(), 10000);
        const wltcl::core::LoadingBay& simulated = devices.simulatedDevices()->bay();
        // A standard sweep of the bay, as the first Scan gives it: the boards get a few dozen points.
        const wltcl::core::Cloud standard = wltcl::core::scanScene(simulated.scene, simulated.scanner, simulated.platformFromWorld, 3);
        SiteSetupDialog dialog(standard, nullptr, &devices);
        std::array<std::size_t, 4> before{};
        std::vector<int> fitted;
        for (int board = 0; board < 4; ++board) {
            const Eigen::Vector3d centre = wltcl::core::zUpFromPlatform() *
                                           (simulated.platformFromWorld * simulated.scene.reflectorCentres[static_cast<std::size_t>(board)]);
            dialog.assignRegion(board, wltcl::core::SelectionRegion::box(centre - Eigen::Vector3d::Constant(0.5),
                                                                         centre + Eigen::Vector3d::Constant(0.5)));
            if (dialog.fit(board)) {  // the parked truck hides the far boards from the scanner
                before[static_cast<std::size_t>(board)] = dialog.fit(board)->pointCount;
                fitted.push_back(board);
            }
        }
        QVERIFY(fitted.size() >= 2);
        QSignalSpy swept(&devices, &wltcl::ui::DeviceSession::boardsSwept);
        QVERIFY(dialog.sweepBoardsInDetail());
        QVERIFY(swept.wait(120000));
        for (const int board : fitted) {
            QVERIFY2(dialog.fit(board).has_value(), qPrintable(dialog.boardStatus(board)));
            const std::size_t after = dialog.fit(board)->pointCount;
            QVERIFY2(after >= 2 * before[static_cast<std::size_t>(board)],
                     qPrintable(QStringLiteral("P%1: %2 -> %3 points").arg(board + 1).arg(before[static_cast<std::size_t>(board)]).arg(after)));
            const Eigen::Vector3d truth = wltcl::core::zUpFromPlatform() *
                                          (simulated.platformFromWorld * simulated.scene.reflectorCentres[static_cast<std::size_t>(board)]);
            // The boards end with about a hundred points, so the sparse boards' target holds (issue 13:
            // within 2 cm). On a loaded machine the simulated devices' clocks jitter by tens of
            // milliseconds, which at 1 deg/s moves a board 10 m away by up to a centimetre; the
            // emulator keeps fewer lines too, and the fit's own sigma then says so.
            const double allowed = std::max(0.02, 3.0 * dialog.fit(board)->uncertainty);
            const double error = (dialog.fit(board)->centre - truth).norm();
            QVERIFY2(error < allowed, qPrintable(QStringLiteral("P%1 off by %2 m, allowed %3 m (%4 points): %5")
                                                     .arg(board + 1)
                                                     .arg(error)
                                                     .arg(allowed)
                                                     .arg(after)
                                                     .arg(dialog.boardStatus(board))));
        }
    }

    void aDepthLimitShortOfTheBoardsSelectsNothing() {
        SiteSetupDialog dialog(bay().scene);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.setDepthLimit(0.5);  // the camera is far above the bay
        dragAround(dialog.view()->interactionSurface(), pixelOf(*dialog.view(), bay().boardInView(0)), 18);
        QVERIFY(!dialog.fit(0));
        dialog.setDepthLimit(0.0);
        dragAround(dialog.view()->interactionSurface(), pixelOf(*dialog.view(), bay().boardInView(0)), 18);
        QVERIFY2(dialog.fit(0).has_value(), qPrintable(dialog.boardStatus(0)));
    }

    void aDragOverBareGroundSaysWhatIsWrong() {
        SiteSetupDialog dialog(bay().scene);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        const Eigen::Vector3d between = 0.5 * (bay().boardInView(0) + bay().boardInView(1));
        dragAround(dialog.view()->interactionSurface(), pixelOf(*dialog.view(), between), 10);
        QVERIFY(!dialog.fit(0));
        QVERIFY2(dialog.boardStatus(0).contains(QStringLiteral("P1")), qPrintable(dialog.boardStatus(0)));
        QCOMPARE(dialog.currentBoard(), 0);  // stays on the board that failed
        QVERIFY(!dialog.result());
    }
};

int main(int argc, char** argv) {
    wltcl::ui::VtkBridgeWidget::setDefaultSurfaceFormat();
    QApplication application(argc, argv);
    SiteSetupTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "site_setup_test.moc"
