#include "wltcl/hardware/lidar/lakibeam_config.h"

#include <QEventLoop>
#include <QNetworkAccessManager>
#include <QNetworkReply>

namespace wltcl::hardware {

LakibeamConfigClient::LakibeamConfigClient(Settings settings) : settings_(std::move(settings)) {}

std::optional<QByteArray> LakibeamConfigClient::request(const QByteArray& verb, const QString& path, const QByteArray& body) {
    QNetworkAccessManager network;
    QUrl url = settings_.base;
    url.setPath(path);
    QString lastProblem;
    for (int attempt = 1; attempt <= std::max(1, settings_.attempts); ++attempt) {
        QNetworkRequest request(url);
        request.setHeader(QNetworkRequest::ContentTypeHeader, QStringLiteral("application/json"));
        request.setTransferTimeout(static_cast<int>(settings_.timeout.count()));
        QNetworkReply* reply = network.sendCustomRequest(request, verb, body);
        QEventLoop loop;
        QObject::connect(reply, &QNetworkReply::finished, &loop, &QEventLoop::quit);
        loop.exec();
        const int status = reply->attribute(QNetworkRequest::HttpStatusCodeAttribute).toInt();
        const QByteArray answer = reply->readAll();
        const bool transportOk = reply->error() == QNetworkReply::NoError || status != 0;
        lastProblem = transportOk ? QStringLiteral("HTTP %1").arg(status) : reply->errorString();
        reply->deleteLater();
        if (status == 200) return answer;
        if (transportOk && status >= 400 && status < 500) break;  // the sensor refused the value: retrying will not help
    }
    error_ = QStringLiteral("%1 %2: %3").arg(QString::fromLatin1(verb), url.toString(), lastProblem);
    return std::nullopt;
}

bool LakibeamConfigClient::put(const QString& path, const QByteArray& body) { return request("PUT", path, body).has_value(); }

std::optional<LakibeamOverview> LakibeamConfigClient::overview() {
    const auto answer = request("GET", QStringLiteral("/api/v1/sensor/overview"));
    if (!answer) return std::nullopt;
    return parseLakibeamOverview(*answer, error_);
}

bool LakibeamConfigClient::setScanFrequency(int hertz) {
    if (hertz != 10 && hertz != 20 && hertz != 25 && hertz != 30) {
        error_ = QStringLiteral("scan frequency must be 10, 20, 25 or 30 Hz, not %1").arg(hertz);
        return false;
    }
    return put(QStringLiteral("/api/v1/sensor/scanfreq"), QByteArray::number(hertz));
}

bool LakibeamConfigClient::setLaserEnabled(bool enabled) {
    return put(QStringLiteral("/api/v1/sensor/laser_enable"), enabled ? "true" : "false");
}

bool LakibeamConfigClient::setScanRange(int startDegrees, int stopDegrees) {
    if (startDegrees < 45 || stopDegrees > 315 || stopDegrees <= startDegrees) {
        error_ = QStringLiteral("scan range must lie within 45..315 degrees with stop above start, not %1..%2")
                     .arg(startDegrees)
                     .arg(stopDegrees);
        return false;
    }
    return put(QStringLiteral("/api/v1/sensor/scan_range/start"), QByteArray::number(startDegrees)) &&
           put(QStringLiteral("/api/v1/sensor/scan_range/stop"), QByteArray::number(stopDegrees));
}

}  // namespace wltcl::hardware
