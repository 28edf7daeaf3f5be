#pragma once

#include <QCoreApplication>

namespace wltcl::hardware {

// SIGINT and SIGTERM (Ctrl+C, systemd stopping the service, a shutdown) end the application's
// event loop like its Quit does, instead of killing the process where it stands: the programs
// that drive the platform then cancel a running sweep, which sends STOP, before they exit.
// The handler only sets a flag (all a signal handler may safely do); a timer on the event loop
// turns it into QCoreApplication::quit(). Call once, after the application object exists.
void quitOnTerminationSignals(QCoreApplication& application);

}  // namespace wltcl::hardware
