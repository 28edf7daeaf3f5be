#include "wltcl/hardware/common/termination_signals.h"

#include <QTimer>

#include <atomic>
#include <csignal>

namespace wltcl::hardware {
namespace {

std::atomic<bool> requested{false};

extern "C" void noteTerminationSignal(int) { requested = true; }

}  // namespace

void quitOnTerminationSignals(QCoreApplication& application) {
    struct sigaction action {};
    action.sa_handler = noteTerminationSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    auto* watch = new QTimer(&application);
    QObject::connect(watch, &QTimer::timeout, &application, [] {
        if (requested) QCoreApplication::quit();
    });
    watch->start(50);
}

}  // namespace wltcl::hardware
