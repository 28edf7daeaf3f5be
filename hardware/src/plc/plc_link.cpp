#include "wltcl/hardware/plc/plc_link.h"

namespace wltcl::hardware {

PlcLink::PlcLink(PlcClient::Settings settings, std::chrono::milliseconds pollInterval, QObject* parent)
    : QObject(parent), client_(std::move(settings)), pollInterval_(pollInterval) {
    qRegisterMetaType<wltcl::hardware::PlcStatus>();
    // Statuses read by jobs (a sweep) reach the displays too; the link's own polls emit below.
    client_.setStatusObserver([this](const PlcStatus& status) {
        if (inJob_ && confirmed_) emit statusChanged(status);
    });
}

PlcLink::~PlcLink() { stop(); }

void PlcLink::start() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_) return;
    running_ = true;
    worker_ = std::thread([this] { run(); });
}

void PlcLink::stop() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        running_ = false;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
    client_.disconnect();
}

void PlcLink::post(Job job) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        jobs_.push_back(std::move(job));
    }
    wake_.notify_all();
}

void PlcLink::run() {
    while (true) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!running_) return;
        }
        if (!ensureConnected()) {
            failWaitingJobs();
            continue;
        }
        stopOwedMotion();
        pollOnce();
        if (client_.connected()) {
            inJob_ = true;
            runJobs();
            inJob_ = false;
        }
        waitFor(pollInterval_);
    }
}

bool PlcLink::ensureConnected() {
    if (client_.connected()) return true;
    if (client_.connect()) {
        backoff_.reset();
        frozenPolls_ = 0;
        confirmed_ = haveAlive_ = false;  // up only once PLC_ALIVE is seen counting
        return true;
    }
    lose(client_.lastError().message);
    waitFor(backoff_.next());
    return false;
}

void PlcLink::pollOnce() {
    const auto status = client_.poll();
    if (!status) {
        lose(client_.lastError().message);
        return;
    }
    // A PLC whose program stopped still answers Modbus; only its counter tells.
    const bool counting = haveAlive_ && status->plcAlive != lastAlive_;
    frozenPolls_ = counting || !haveAlive_ ? 0 : frozenPolls_ + 1;
    lastAlive_ = status->plcAlive;
    haveAlive_ = true;
    if (frozenPolls_ >= kFrozenPollLimit) {
        client_.disconnect();
        lose("PLC_ALIVE has not changed for " + std::to_string(frozenPolls_) + " polls: the PLC program is not running");
        return;
    }
    if (counting && !confirmed_) {
        confirmed_ = true;
        lossReported_ = false;
        emit linkRestored();
    }
    if (confirmed_) emit statusChanged(*status);
}

std::optional<PlcLink::Job> PlcLink::takeJob() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (jobs_.empty() || !running_) return std::nullopt;
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    return job;
}

// An exception must not end the worker thread (std::terminate, with the platform perhaps
// still moving): the job is over, and the platform is stopped before anything else runs.
void PlcLink::runGuarded(const Job& job) {
    QString thrown;
    try {
        job(client_);
        return;
    } catch (const std::exception& error) {
        thrown = QString::fromUtf8(error.what());
    } catch (...) {
        thrown = QStringLiteral("an unknown exception");
    }
    stopOwed_ = true;
    stopOwedBecause_ = QStringLiteral("a job on the PLC failed (%1)").arg(thrown);
    emit jobFailed(thrown);
}

void PlcLink::runJobs() {
    while (const auto job = takeJob()) {
        runGuarded(*job);
        if (stopOwed_) stopOwedMotion();
        if (!client_.connected()) {  // the job hit a link error: reconnect, and stop first
            stopOwed_ = true;
            stopOwedBecause_ = QStringLiteral("the link came back after it was lost during a platform move");
            return;
        }
    }
}

void PlcLink::failWaitingJobs() {
    while (const auto job = takeJob()) {
        inJob_ = true;
        runGuarded(*job);  // every call fails with "not connected to the PLC"; the job reports it
        inJob_ = false;
    }
}

void PlcLink::stopOwedMotion() {
    if (!stopOwed_ || !client_.connected()) return;
    const bool acknowledged = client_.send(plc::Command::Stop);
    if (acknowledged) {
        stopOwed_ = false;
        emit platformStopped(true, stopOwedBecause_ + QStringLiteral(": STOP sent and acknowledged"));
        return;
    }
    if (!client_.connected()) return;  // lost again: the next reconnect tries again
    stopOwed_ = false;
    emit platformStopped(false, stopOwedBecause_ + QStringLiteral(", and STOP was not acknowledged (%1): check the platform before the next sweep")
                                    .arg(QString::fromStdString(client_.lastError().message)));
}

void PlcLink::lose(const std::string& reason) {
    if (lossReported_) return;  // once per loss, not once per retry
    lossReported_ = true;
    emit linkLost(QString::fromStdString(reason));
}

void PlcLink::waitFor(std::chrono::milliseconds duration) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, duration, [this] { return !running_ || !jobs_.empty(); });
}

}  // namespace wltcl::hardware
