#include "wltcl/hardware/lidar/lakibeam_config.h"

#include <QJsonDocument>
#include <QJsonObject>

namespace wltcl::hardware {

std::optional<LakibeamOverview> parseLakibeamOverview(const QByteArray& answer, QString& error) {
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(answer, &parseError);
    if (!document.isObject()) {
        error = QStringLiteral("GET /api/v1/sensor/overview: not a JSON object (%1)").arg(parseError.errorString());
        return std::nullopt;
    }
    const QJsonObject o = document.object();
    LakibeamOverview overview;
    overview.scanFrequencyHz = o.value(QStringLiteral("scanfreq")).toInt();
    overview.motorRpm = o.value(QStringLiteral("motor_rpm")).toInt();
    overview.laserEnabled = o.value(QStringLiteral("laser_enable")).toBool();
    overview.resolutionDegrees = o.value(QStringLiteral("resolution")).toDouble();
    const QJsonObject range = o.value(QStringLiteral("scan_range")).toObject();
    overview.scanStartDegrees = range.value(QStringLiteral("start")).toInt();
    overview.scanStopDegrees = range.value(QStringLiteral("stop")).toInt();
    const QJsonObject host = o.value(QStringLiteral("host")).toObject();
    overview.hostAddress = host.value(QStringLiteral("ip")).toString();
    overview.hostPort = host.value(QStringLiteral("port")).toInt();
    return overview;
}

}  // namespace wltcl::hardware
