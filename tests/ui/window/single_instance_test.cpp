// One operator application per PC: a second one is told which process runs already.
#include <QCoreApplication>
#include <QTemporaryDir>
#include <QtTest>

#include "wltcl/ui/window/single_instance.h"

using wltcl::ui::SingleInstance;

class SingleInstanceTest : public QObject {
    Q_OBJECT
private slots:
    void aSecondInstanceIsToldWhichOneRuns() {
        QTemporaryDir folder;
        const QString path = folder.filePath(QStringLiteral("data/wltcl.lock"));
        {
            SingleInstance first(path);
            QVERIFY2(first.claimed(), qPrintable(first.problem()));
            SingleInstance second(path);
            QVERIFY(!second.claimed());
            QVERIFY2(second.problem().contains(QStringLiteral("already running")), qPrintable(second.problem()));
            QVERIFY(second.problem().contains(QString::number(QCoreApplication::applicationPid())));
        }
        SingleInstance afterwards(path);  // the first one ended: free again
        QVERIFY2(afterwards.claimed(), qPrintable(afterwards.problem()));
    }
};

QTEST_GUILESS_MAIN(SingleInstanceTest)
#include "single_instance_test.moc"
