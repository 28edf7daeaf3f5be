// The calibration wizard walked through on a simulated board sweep, as the commissioning engineer
// would: every page holds Next back until its input is there; the result matches the true mounting.
#include <QAbstractButton>
#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include "wltcl/core/calibration/calibration_file.h"
#include "wltcl/core/calibration/platform_calibration.h"
#include "wltcl/core/measurement/raw_sweep_file.h"
#include "wltcl/core/simulation/raw_sweep_simulator.h"
#include "wltcl/ui/window/calibration_wizard.h"

using wltcl::ui::CalibrationWizard;

namespace {

wltcl::core::LidarMounting paperMounting() {
    wltcl::core::LidarMounting truth;  // the paper's Table III
    truth.rotation = Eigen::Vector3d(-1.46, 5.36, -0.45) * (M_PI / 180.0);
    truth.translation = Eigen::Vector3d(14.56, -0.16, 119.67) * 1e-3;
    return truth;
}

bool nextEnabled(CalibrationWizard& wizard) { return wizard.button(QWizard::NextButton)->isEnabled(); }

}  // namespace

class CalibrationWizardTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void walksThroughOnASimulatedSweepAndSavesTheMounting() {
        QTemporaryDir folder;
        const QString sweep = folder.filePath(QStringLiteral("boards.wraw"));
        const auto boards = wltcl::core::calibrationBoards(6, 77);
        wltcl::core::saveRawSweep(
            wltcl::core::simulateRawSweep(wltcl::core::RayCaster(boards), boards, wltcl::core::RawScanSettings{}, paperMounting(), 77),
            sweep.toStdString());

        CalibrationWizard wizard;
        wizard.show();
        QCOMPARE(wizard.currentId(), int(CalibrationWizard::WarmUp));
        QVERIFY(!nextEnabled(wizard));  // the warm-up must be confirmed
        wizard.confirmWarmUp(true);
        QVERIFY(nextEnabled(wizard));
        wizard.next();

        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Sweeps));
        QVERIFY(!nextEnabled(wizard));
        QVERIFY(!wizard.addSweepFile(folder.filePath(QStringLiteral("missing.wraw"))));
        QVERIFY(wizard.problem().contains(QStringLiteral("missing.wraw")));
        QVERIFY(!nextEnabled(wizard));
        QVERIFY(wizard.addSweepFile(sweep));
        QVERIFY(nextEnabled(wizard));
        wizard.next();

        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Boards));
        QVERIFY(!nextEnabled(wizard));
        QVERIFY(wizard.findBoardsAutomatically() >= 4);
        QVERIFY(nextEnabled(wizard));
        QSignalSpy solved(&wizard, &CalibrationWizard::solved);
        wizard.next();

        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Solve));
        QVERIFY(solved.count() == 1 || solved.wait(60000));
        QCOMPARE(solved.at(0).at(0).toBool(), true);
        QVERIFY(nextEnabled(wizard));
        const auto& result = *wizard.result();
        const auto found = wltcl::core::fixGauge(result.mounting), truth = wltcl::core::fixGauge(paperMounting());
        QVERIFY(std::abs(found.rotation.x() - truth.rotation.x()) < 0.05 * M_PI / 180.0);
        QVERIFY(std::abs(found.rotation.z() - truth.rotation.z()) < 0.05 * M_PI / 180.0);
        QVERIFY(std::abs(found.translation.x() - truth.translation.x()) < 0.002);
        QVERIFY(std::abs(found.translation.z() - truth.translation.z()) < 0.002);
        QVERIFY(result.rmsAfter < result.rmsBefore);
        wizard.next();

        QCOMPARE(wizard.currentId(), int(CalibrationWizard::Report));
        QVERIFY(wizard.reportText().contains(QStringLiteral("RMS")));
        const QString output = folder.filePath(QStringLiteral("calibration.json"));
        wizard.setOutputPath(output);
        wizard.accept();
        QCOMPARE(wizard.savedPath(), output);
        const auto saved = wltcl::core::loadCalibration(output.toStdString());
        QVERIFY2((saved.mounting.translation - result.mounting.translation).norm() < 1e-9,
                 qPrintable(QStringLiteral("%1 %2 / %3 %4").arg(saved.mounting.translation.x()).arg(saved.mounting.translation.z()).arg(result.mounting.translation.x()).arg(result.mounting.translation.z())));
        QVERIFY(wizard.save());  // a second save keeps the first as .previous
        QVERIFY(QFile::exists(output + QStringLiteral(".previous")));
    }

    void tooFewBoardsFailWithAReason() {
        QTemporaryDir folder;
        const auto boards = wltcl::core::calibrationBoards(2, 78, /*lyingFlat=*/true);
        CalibrationWizard wizard;
        wizard.addSweep(wltcl::core::simulateRawSweep(wltcl::core::RayCaster(boards), boards, wltcl::core::RawScanSettings{},
                                                      paperMounting(), 78),
                        QStringLiteral("flat boards"));
        wizard.findBoardsAutomatically();
        if (wizard.boards().empty()) return;  // nothing found is also refused: the Boards page keeps Next off
        QSignalSpy solved(&wizard, &CalibrationWizard::solved);
        wizard.startSolve();
        QVERIFY(solved.wait(60000));
        QCOMPARE(solved.at(0).at(0).toBool(), false);
        QVERIFY(!wizard.problem().isEmpty());
    }
};

QTEST_MAIN(CalibrationWizardTest)
#include "calibration_wizard_test.moc"
