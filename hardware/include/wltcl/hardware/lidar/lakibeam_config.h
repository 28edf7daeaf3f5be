#pragma once

#include <QByteArray>
#include <QString>
#include <QUrl>

#include <chrono>
#include <optional>

namespace wltcl::hardware {

// What GET /api/v1/sensor/overview reports (hardware-interface.md 2.3).
struct LakibeamOverview {
    int scanFrequencyHz = 0;
    int motorRpm = 0;
    bool laserEnabled = false;
    double resolutionDegrees = 0.0;
    int scanStartDegrees = 0, scanStopDegrees = 0;
    QString hostAddress;
    int hostPort = 0;

    // The firmware reports resolution 4.00 while the laser is stopped.
    bool laserStopped() const { return !laserEnabled || resolutionDegrees >= 4.0 || motorRpm == 0; }
};

// The sensor's answer to GET /api/v1/sensor/overview; empty, with the reason in `error`, when it
// is not a JSON object. Fields that are missing or of another type read as 0 / false / empty.
std::optional<LakibeamOverview> parseLakibeamOverview(const QByteArray& answer, QString& error);

// The Lakibeam 1's HTTP configuration API (SDK LakiBeamHTTP.h): PUT the raw value as the body,
// success is HTTP 200. The sensor's web server drops many requests while it streams, so every
// request has a short timeout and is retried. Blocking calls: use it from a worker thread or
// the CLI, never from the GUI thread. Values are checked before anything is sent.
class LakibeamConfigClient {
public:
    struct Settings {
        QUrl base{QStringLiteral("http://192.168.198.2")};
        std::chrono::milliseconds timeout{1000};
        int attempts = 3;
    };

    explicit LakibeamConfigClient(Settings settings);

    std::optional<LakibeamOverview> overview();
    bool setScanFrequency(int hertz);                    // 10, 20, 25 or 30
    bool setLaserEnabled(bool enabled);
    bool setScanRange(int startDegrees, int stopDegrees);  // 45..315, stop above start

    // Why the last call failed: the value, the endpoint, or the HTTP status.
    const QString& lastError() const { return error_; }

private:
    std::optional<QByteArray> request(const QByteArray& verb, const QString& path, const QByteArray& body = {});
    bool put(const QString& path, const QByteArray& body);

    Settings settings_;
    QString error_;
};

}  // namespace wltcl::hardware
