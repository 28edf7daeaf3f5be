// The Modbus worker thread against the simulated PLC: status flow, loss, recovery, posted jobs.
#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "wltcl/hardware/plc/plc_emulator.h"
#include "wltcl/hardware/plc/plc_link.h"

namespace wltcl::hardware {
namespace {

using namespace plc;
using namespace std::chrono_literals;

// Records what the link reports, from the worker thread (direct connections).
class Observer {
public:
    explicit Observer(PlcLink& link) {
        QObject::connect(&link, &PlcLink::statusChanged, &link, [this](const PlcStatus& s) { update([&] { last_ = s, ++statuses_; }); },
                         Qt::DirectConnection);
        QObject::connect(&link, &PlcLink::linkLost, &link, [this](const QString& r) { update([&] { reasons_.push_back(r.toStdString()); }); },
                         Qt::DirectConnection);
        QObject::connect(&link, &PlcLink::linkRestored, &link, [this] { update([&] { ++restored_; }); }, Qt::DirectConnection);
        QObject::connect(&link, &PlcLink::jobFailed, &link, [this](const QString& what) { update([&] { failures_.push_back(what.toStdString()); }); },
                         Qt::DirectConnection);
        QObject::connect(&link, &PlcLink::platformStopped, &link,
                         [this](bool acknowledged, const QString& detail) {
                             update([&] { stops_.push_back({acknowledged, detail.toStdString()}); });
                         },
                         Qt::DirectConnection);
    }
    template <typename Condition>
    bool waitFor(Condition condition, std::chrono::milliseconds limit = 10s) {
        std::unique_lock<std::mutex> lock(mutex_);
        return changed_.wait_for(lock, limit, [&] { return condition(*this); });
    }
    PlcStatus last_;
    int statuses_ = 0, restored_ = 0;
    std::vector<std::string> reasons_;
    std::vector<std::pair<bool, std::string>> stops_;
    std::vector<std::string> failures_;

private:
    template <typename Change>
    void update(Change change) {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            change();
        }
        changed_.notify_all();
    }
    std::mutex mutex_;
    std::condition_variable changed_;
};

PlcClient::Settings settingsFor(int port) {
    PlcClient::Settings settings;
    settings.port = port;
    settings.responseTimeout = 300ms;
    return settings;
}

// Enabled, homed, and on its way to 90 deg at 2 deg/s: 45 s of platform motion.
bool startALongMove(PlcClient& client) {
    client.send(Command::Enable);
    client.send(Command::Home);
    for (int i = 0; i < 200; ++i) {
        const auto status = client.poll();
        if (status && status->has(kHomed) && status->has(kInPosition)) break;
        std::this_thread::sleep_for(20ms);
    }
    PlcCommandArguments move;
    move.targetMdeg = 90'000;
    move.speedMdps = 2'000;
    move.accelerationMdps2 = 20'000;
    return client.send(Command::MoveAbs, move);
}

TEST(PlcLinkTest, StatusFlowsAndPostedCommandsRunOnTheWorker) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    PlcLink link(settingsFor(plc.port()), 50ms);
    Observer observer(link);
    link.start();
    ASSERT_TRUE(observer.waitFor([](const Observer& o) { return o.restored_ == 1 && o.statuses_ >= 3; }));
    link.post([](PlcClient& client) {
        client.send(Command::Enable);
        client.send(Command::Home);
    });
    EXPECT_TRUE(observer.waitFor([](const Observer& o) { return o.last_.has(kHomed) && o.last_.has(kInPosition); }));
    // Polling alone feeds the watchdog: well past its 1 s, no PC_COMM_LOST.
    const int seen = observer.statuses_;
    EXPECT_TRUE(observer.waitFor([&](const Observer& o) { return o.statuses_ > seen + 25; }));
    EXPECT_FALSE(observer.last_.has(kPcCommLost));
    EXPECT_TRUE(observer.reasons_.empty());
}

TEST(PlcLinkTest, ALostPlcIsReportedOnceAndTheLinkComesBack) {
    auto plc = std::make_unique<PlcEmulator>();
    ASSERT_TRUE(plc->start());
    const int port = plc->port();
    PlcLink link(settingsFor(port), 50ms);
    Observer observer(link);
    link.start();
    ASSERT_TRUE(observer.waitFor([](const Observer& o) { return o.restored_ == 1; }));
    plc.reset();  // the PLC goes away
    ASSERT_TRUE(observer.waitFor([](const Observer& o) { return !o.reasons_.empty(); }));
    std::this_thread::sleep_for(1500ms);  // several reconnect attempts
    EXPECT_EQ(observer.reasons_.size(), 1u) << "one alarm per loss, not one per retry";

    PlcEmulator again;
    ASSERT_TRUE(again.start("127.0.0.1", port)) << again.error();
    EXPECT_TRUE(observer.waitFor([](const Observer& o) { return o.restored_ == 2 && o.last_.protocolVersion == kProtocolVersion; }));
}

TEST(PlcLinkTest, AFrozenPlcProgramCountsAsLost) {
    PlcEmulator plc;
    ASSERT_TRUE(plc.start());
    PlcLink link(settingsFor(plc.port()), 50ms);
    Observer observer(link);
    link.start();
    ASSERT_TRUE(observer.waitFor([](const Observer& o) { return o.statuses_ >= 2; }));
    plc.freezeProgram(true);
    ASSERT_TRUE(observer.waitFor([](const Observer& o) { return !o.reasons_.empty(); }));
    EXPECT_NE(observer.reasons_.front().find("PLC_ALIVE"), std::string::npos) << observer.reasons_.front();
    std::this_thread::sleep_for(1000ms);  // Modbus still answers, but a frozen PLC is not "back"
    EXPECT_EQ(observer.restored_, 1);
    EXPECT_EQ(observer.reasons_.size(), 1u);
    plc.freezeProgram(false);
    EXPECT_TRUE(observer.waitFor([](const Observer& o) { return o.restored_ >= 2; }));
}

// A job posted while the PLC is unreachable must not wait for it (the operator's Cancel would
// not reach it): it runs against the disconnected client and meets the link error.
TEST(PlcLinkTest, AJobPostedWhileThePlcIsDownReportsInsteadOfWaiting) {
    int port = 0;
    {
        PlcEmulator gone;
        ASSERT_TRUE(gone.start());
        port = gone.port();
    }
    PlcLink link(settingsFor(port), 50ms);
    Observer observer(link);
    link.start();
    ASSERT_TRUE(observer.waitFor([](const Observer& o) { return !o.reasons_.empty(); }));
    std::mutex mutex;
    std::condition_variable done;
    std::optional<PlcErrorKind> kind;
    link.post([&](PlcClient& client) {
        const bool sent = client.send(Command::Enable);
        std::lock_guard<std::mutex> lock(mutex);
        kind = sent ? PlcErrorKind::None : client.lastError().kind;
        done.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    ASSERT_TRUE(done.wait_for(lock, 5s, [&] { return kind.has_value(); })) << "the job is still waiting for the link";
    EXPECT_EQ(*kind, PlcErrorKind::Link);
}

// A link up on a running PLC emulator, for the tests that move the platform and break things.
class PlcLinkDuringAMoveTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(plc.start());
        link = std::make_unique<PlcLink>(settingsFor(plc.port()), 50ms);
        observer = std::make_unique<Observer>(*link);
        link->start();
        ASSERT_TRUE(observer->waitFor([](const Observer& o) { return o.restored_ == 1; }));
    }
    // The PLC's status, as the link reports it, shows the platform at rest within a few seconds.
    bool platformComesToRest() {
        return observer->waitFor([](const Observer& o) { return !o.last_.has(kMoving) && o.last_.speedMdps == 0; }, 3s);
    }
    PlcEmulator plc;
    std::unique_ptr<PlcLink> link;
    std::unique_ptr<Observer> observer;
};

// The link drops while the platform moves: the job ends on the link error, the link comes back
// within a fraction of a second and the PLC's watchdog never trips. The reconnect must stop the
// platform, or it finishes its move unattended.
TEST_F(PlcLinkDuringAMoveTest, ALinkLostDuringAMoveIsFollowedByStopOnReconnect) {
    link->post([&](PlcClient& client) {
        ASSERT_TRUE(startALongMove(client)) << client.lastError().message;
        plc.dropConnection();
        for (int i = 0; i < 100 && client.connected(); ++i) {
            client.poll();
            std::this_thread::sleep_for(20ms);
        }
    });
    ASSERT_TRUE(observer->waitFor([](const Observer& o) { return !o.stops_.empty(); }));
    EXPECT_TRUE(observer->stops_.front().first) << observer->stops_.front().second;
    EXPECT_TRUE(platformComesToRest()) << "the platform is still moving at " << observer->last_.speedMdps << " mdeg/s";
}

// A job that throws mid-move (a bug, memory exhausted) used to end the worker thread, and the
// program with it, the platform still turning. The worker goes on: the platform is stopped,
// the failure reported, and the next job runs.
TEST_F(PlcLinkDuringAMoveTest, AJobThatThrowsMidMoveStopsThePlatformAndTheLinkGoesOn) {
    link->post([](PlcClient& client) {
        if (!startALongMove(client)) return;
        throw std::runtime_error("out of memory, say");
    });
    ASSERT_TRUE(observer->waitFor([](const Observer& o) { return !o.stops_.empty(); }));
    EXPECT_TRUE(observer->stops_.front().first) << observer->stops_.front().second;
    EXPECT_NE(observer->stops_.front().second.find("a job on the PLC failed (out of memory, say)"), std::string::npos)
        << observer->stops_.front().second;
    ASSERT_EQ(observer->failures_.size(), 1u);
    EXPECT_EQ(observer->failures_.front(), "out of memory, say");
    EXPECT_TRUE(platformComesToRest()) << "the platform is still moving at " << observer->last_.speedMdps << " mdeg/s";
    std::atomic<bool> ranAfter{false};
    link->post([&](PlcClient&) { ranAfter = true; });
    EXPECT_TRUE(observer->waitFor([&](const Observer&) { return ranAfter.load(); }, 3s));
}

}  // namespace
}  // namespace wltcl::hardware
