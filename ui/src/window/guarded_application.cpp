#include "wltcl/ui/window/guarded_application.h"

#include <QMetaObject>

#include <cstdio>
#include <exception>

namespace wltcl::ui {

GuardedApplication::GuardedApplication(int& argc, char** argv) : QApplication(argc, argv) {}

bool GuardedApplication::notify(QObject* receiver, QEvent* event) {
    QString what;
    try {
        return QApplication::notify(receiver, event);
    } catch (const std::exception& error) {
        what = QString::fromUtf8(error.what());
    } catch (...) {
        what = QStringLiteral("an exception that is not a std::exception");
    }
    std::fprintf(stderr, "wltcl: internal error: %s\n", qPrintable(what));
    QMetaObject::invokeMethod(this, [this, what] { emit eventFailed(what); }, Qt::QueuedConnection);
    return false;
}

}  // namespace wltcl::ui
