#pragma once

#include <QApplication>
#include <QString>

namespace wltcl::ui {

// The GUI's event loop as the boundary that catches: an exception escaping a slot or an event
// handler (a bug, memory exhausted) would otherwise end the program where it stands, with a
// sweep perhaps running. Here the event is abandoned, the program goes on, and `eventFailed`
// (queued, so no dialog opens inside the failed handler) tells the operator what was thrown.
class GuardedApplication : public QApplication {
    Q_OBJECT
public:
    GuardedApplication(int& argc, char** argv);

    bool notify(QObject* receiver, QEvent* event) override;

signals:
    void eventFailed(const QString& what);
};

}  // namespace wltcl::ui
