// An exception escaping a slot or an event handler abandons that event, not the program: the
// operator is told what was thrown and the window goes on serving events.
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTimer>
#include <QtTest>

#include <stdexcept>

#include "wltcl/ui/window/guarded_application.h"
#include "wltcl/ui/window/log_dock.h"
#include "wltcl/ui/window/main_window.h"

class GuardedApplicationTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void anExceptionFromASlotIsReportedAndTheProgramGoesOn() {
        auto* application = qobject_cast<wltcl::ui::GuardedApplication*>(QCoreApplication::instance());
        QVERIFY(application);
        wltcl::ui::MainWindow window;
        connect(application, &wltcl::ui::GuardedApplication::eventFailed, &window, &wltcl::ui::MainWindow::reportInternalError);
        QSignalSpy failed(application, &wltcl::ui::GuardedApplication::eventFailed);
        QTimer::singleShot(0, &window, [] { throw std::runtime_error("the locator ran out of memory"); });
        QVERIFY(failed.wait(5000));
        QCOMPARE(failed.at(0).at(0).toString(), QStringLiteral("the locator ran out of memory"));
        QTRY_VERIFY(window.logDock()->shownText().contains(QStringLiteral("Internal error: the locator ran out of memory")));
        // The event loop still serves the window.
        bool served = false;
        QTimer::singleShot(0, &window, [&served] { served = true; });
        QTRY_VERIFY(served);
    }
};

int main(int argc, char** argv) {
    wltcl::ui::GuardedApplication application(argc, argv);
    GuardedApplicationTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "guarded_application_test.moc"
