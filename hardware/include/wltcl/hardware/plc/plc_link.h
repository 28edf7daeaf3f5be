#pragma once

#include <QObject>
#include <QString>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "wltcl/hardware/plc/plc_client.h"

namespace wltcl::hardware {

// The one Modbus worker thread of hardware-interface.md 4.1: it owns the PlcClient (a libmodbus
// context is not thread-safe), polls block S with the heartbeat, reconnects with back-off, and
// declares the PLC lost on a link error or when PLC_ALIVE stops counting. Other work on the PLC
// (commands, a sweep) is posted to run on this thread between polls, so one connection serves
// everything, as the S7-1200's MB_SERVER allows only one. Signals are emitted from the worker;
// connect them queued to GUI objects.
class PlcLink : public QObject {
    Q_OBJECT
public:
    using Job = std::function<void(PlcClient&)>;

    explicit PlcLink(PlcClient::Settings settings, std::chrono::milliseconds pollInterval = std::chrono::milliseconds(100),
                     QObject* parent = nullptr);
    ~PlcLink() override;

    void start();
    void stop();
    // Runs `job` on the worker with the client. While the link is down a job does not wait for
    // it: it runs at once against the disconnected client, meets the link error and reports it
    // (before, a job posted then waited forever and ignored Cancel).
    void post(Job job);

    // Polls without change of PLC_ALIVE after which the PLC counts as lost (3.6: about 0.5 s).
    static constexpr int kFrozenPollLimit = 5;

signals:
    void statusChanged(const wltcl::hardware::PlcStatus& status);
    void linkLost(const QString& reason);
    void linkRestored();  // connected and PLC_ALIVE counting
    // After a job (a sweep, a move) lost the link, the reconnect sends STOP before anything
    // else: the PLC's watchdog would not trip once heartbeats resume, and the platform would
    // finish its move unattended. `acknowledged` false: STOP was not acknowledged either.
    void platformStopped(bool acknowledged, const QString& detail);
    // A job threw (a bug, memory exhausted): the worker goes on, STOP is sent as after a lost
    // link (the job may have left the platform moving), and what was thrown is reported. The
    // job's own completion never comes: whoever posted it must take this as its end.
    void jobFailed(const QString& what);

private:
    void run();
    bool ensureConnected();
    void pollOnce();
    std::optional<Job> takeJob();
    void runJobs();
    void failWaitingJobs();
    void runGuarded(const Job& job);
    void stopOwedMotion();
    void lose(const std::string& reason);
    void waitFor(std::chrono::milliseconds duration);

    PlcClient client_;
    std::chrono::milliseconds pollInterval_;
    ReconnectBackoff backoff_;
    std::thread worker_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Job> jobs_;
    bool running_ = false;
    bool lossReported_ = false, confirmed_ = false, haveAlive_ = false;
    bool inJob_ = false;  // worker thread only
    bool stopOwed_ = false;  // a job ended on a link error or threw; worker thread only
    QString stopOwedBecause_;
    int frozenPolls_ = 0;
    std::uint16_t lastAlive_ = 0;
};

}  // namespace wltcl::hardware

Q_DECLARE_METATYPE(wltcl::hardware::PlcStatus)
