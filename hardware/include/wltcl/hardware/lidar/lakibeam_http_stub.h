#pragma once

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>

class QThread;
class QTcpServer;
class QTcpSocket;

namespace wltcl::hardware {

// The Lakibeam 1's configuration web server, for the simulated devices and the tests: the
// endpoints of hardware-interface.md 2.3 over real HTTP on loopback, on its own thread. Like the
// real one it can arrive with the laser off, and it can be told to drop requests (the real
// server answers about one in three while streaming) or answer late.
class LakibeamHttpStub : public QObject {
    Q_OBJECT
public:
    struct State {
        int scanFrequencyHz = 25;
        bool laserEnabled = true;
        int scanStartDegrees = 45, scanStopDegrees = 315;
        QString hostAddress = QStringLiteral("127.0.0.1");
        int hostPort = 2368;
    };

    LakibeamHttpStub();
    explicit LakibeamHttpStub(State initial);
    ~LakibeamHttpStub() override;

    // Listens on 127.0.0.1:port (0 picks a free one); false with the reason in error().
    bool start(quint16 port = 0);
    void stop();
    quint16 port() const { return port_; }
    QString error() const { return error_; }

    State state() const;
    // Called on the stub's thread after every accepted change (the LiDAR emulator follows it).
    void onChange(std::function<void(const State&)> listener);

    // Of every `n` requests, the first n - 1 are dropped without an answer (0: answer all).
    void dropRequests(int everyNth) { dropEvery_ = everyNth; }
    void setReplyDelay(int milliseconds) { delayMs_ = milliseconds; }
    int requestsSeen() const { return requests_.load(); }

private:
    void serve(QTcpSocket* socket);
    QByteArray answer(const QByteArray& method, const QByteArray& path, const QByteArray& body, int& status);

    std::unique_ptr<QThread> thread_;
    QObject* context_ = nullptr;    // lives on thread_: work is queued to it
    QTcpServer* server_ = nullptr;  // lives on thread_
    quint16 port_ = 0;
    QString error_;
    mutable std::mutex mutex_;
    State state_;
    std::function<void(const State&)> listener_;
    std::atomic<int> dropEvery_{0}, delayMs_{0}, requests_{0};
};

}  // namespace wltcl::hardware
