#include "wltcl/hardware/lidar/lakibeam_http_stub.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QSemaphore>
#include <QTcpServer>
#include <QTcpSocket>
#include <QThread>

namespace wltcl::hardware {
namespace {

constexpr int kLargestRequest = 16 * 1024;

QByteArray statusLine(int status) {
    switch (status) {
        case 200: return "200 OK";
        case 400: return "400 Bad Request";
        case 404: return "404 Not Found";
        default: return "405 Method Not Allowed";
    }
}

std::optional<int> integerBody(const QByteArray& body) {
    bool ok = false;
    const int value = body.trimmed().toInt(&ok);
    return ok ? std::optional<int>(value) : std::nullopt;
}

}  // namespace

LakibeamHttpStub::LakibeamHttpStub() : LakibeamHttpStub(State{}) {}

LakibeamHttpStub::LakibeamHttpStub(State initial) : state_(std::move(initial)) {}

LakibeamHttpStub::~LakibeamHttpStub() { stop(); }

bool LakibeamHttpStub::start(quint16 port) {
    stop();
    thread_ = std::make_unique<QThread>();
    context_ = new QObject;
    context_->moveToThread(thread_.get());
    QObject::connect(thread_.get(), &QThread::finished, context_, &QObject::deleteLater);
    thread_->start();
    bool listening = false;
    QSemaphore ready;
    QMetaObject::invokeMethod(context_, [&] {
        server_ = new QTcpServer;
        listening = server_->listen(QHostAddress::LocalHost, port);
        port_ = server_->serverPort();
        if (!listening) error_ = server_->errorString();
        QObject::connect(server_, &QTcpServer::newConnection, server_, [this] {
            while (QTcpSocket* socket = server_->nextPendingConnection()) serve(socket);
        });
        ready.release();
    }, Qt::QueuedConnection);
    ready.acquire();
    if (!listening) stop();
    return listening;
}

void LakibeamHttpStub::stop() {
    if (!thread_) return;
    QMetaObject::invokeMethod(context_, [this] {
        delete server_;  // closes the listening socket; open connections are its children
        server_ = nullptr;
    }, Qt::BlockingQueuedConnection);
    thread_->quit();
    thread_->wait();
    thread_.reset();
    context_ = nullptr;  // deleted as the thread finished
}

LakibeamHttpStub::State LakibeamHttpStub::state() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return state_;
}

void LakibeamHttpStub::onChange(std::function<void(const State&)> listener) {
    std::lock_guard<std::mutex> lock(mutex_);
    listener_ = std::move(listener);
}

void LakibeamHttpStub::serve(QTcpSocket* socket) {
    socket->setParent(server_);
    auto buffer = std::make_shared<QByteArray>();
    QObject::connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
    QObject::connect(socket, &QTcpSocket::readyRead, socket, [this, socket, buffer] {
        *buffer += socket->readAll();
        if (buffer->size() > kLargestRequest) return socket->abort();
        const int headerEnd = buffer->indexOf("\r\n\r\n");
        if (headerEnd < 0) return;
        const QByteArray header = buffer->left(headerEnd);
        qsizetype length = 0;
        for (const QByteArray& line : header.split('\n'))
            if (line.toLower().startsWith("content-length:")) length = line.mid(15).trimmed().toLongLong();
        if (buffer->size() < headerEnd + 4 + length) return;  // the body is still coming
        const QList<QByteArray> request = header.left(header.indexOf('\r')).split(' ');
        const QByteArray body = buffer->mid(headerEnd + 4, length);
        buffer->clear();
        const int seen = ++requests_;
        if (const int every = dropEvery_; every > 1 && seen % every != 0) return socket->abort();
        if (const int delay = delayMs_; delay > 0) QThread::msleep(static_cast<unsigned long>(delay));
        int status = 400;
        const QByteArray content = request.size() >= 2 ? answer(request[0], request[1], body, status) : QByteArray();
        socket->write("HTTP/1.1 " + statusLine(status) + "\r\nContent-Type: application/json\r\nContent-Length: " +
                      QByteArray::number(content.size()) + "\r\nConnection: close\r\n\r\n" + content);
        socket->disconnectFromHost();
    });
}

QByteArray LakibeamHttpStub::answer(const QByteArray& method, const QByteArray& path, const QByteArray& body, int& status) {
    std::unique_lock<std::mutex> lock(mutex_);
    State& s = state_;
    const bool get = method == "GET", put = method == "PUT";
    const auto changed = [&] {
        status = 200;
        const State now = s;
        const auto listener = listener_;
        lock.unlock();
        if (listener) listener(now);
        return QByteArray();
    };
    status = 200;
    if (path == "/api/v1/sensor/overview" && get) {
        const QJsonObject overview{{QStringLiteral("scanfreq"), s.scanFrequencyHz},
                                   {QStringLiteral("motor_rpm"), s.laserEnabled ? s.scanFrequencyHz * 60 : 0},
                                   {QStringLiteral("laser_enable"), s.laserEnabled},
                                   {QStringLiteral("resolution"), s.laserEnabled ? s.scanFrequencyHz / 100.0 : 4.0},
                                   {QStringLiteral("scan_range"), QJsonObject{{QStringLiteral("start"), s.scanStartDegrees},
                                                                              {QStringLiteral("stop"), s.scanStopDegrees}}},
                                   {QStringLiteral("host"), QJsonObject{{QStringLiteral("ip"), s.hostAddress},
                                                                        {QStringLiteral("port"), s.hostPort}}}};
        return QJsonDocument(overview).toJson(QJsonDocument::Compact);
    }
    if (path == "/api/v1/sensor/scanfreq") {
        if (get) return QByteArray::number(s.scanFrequencyHz);
        const auto value = integerBody(body);
        if (!put || !value || (*value != 10 && *value != 20 && *value != 25 && *value != 30)) return status = put ? 400 : 405, QByteArray();
        s.scanFrequencyHz = *value;
        return changed();
    }
    if (path == "/api/v1/sensor/laser_enable") {
        if (get) return s.laserEnabled ? "true" : "false";
        const QByteArray value = body.trimmed();
        if (!put || (value != "true" && value != "false")) return status = put ? 400 : 405, QByteArray();
        s.laserEnabled = value == "true";
        return changed();
    }
    if (path == "/api/v1/sensor/scan_range/start" || path == "/api/v1/sensor/scan_range/stop") {
        const bool start = path.endsWith("start");
        int& field = start ? s.scanStartDegrees : s.scanStopDegrees;
        if (get) return QByteArray::number(field);
        const auto value = integerBody(body);
        const bool valid = value && *value >= 45 && *value <= 315 && (start ? *value < s.scanStopDegrees : *value > s.scanStartDegrees);
        if (!put || !valid) return status = put ? 400 : 405, QByteArray();
        field = *value;
        return changed();
    }
    status = 404;
    return {};
}

}  // namespace wltcl::hardware
