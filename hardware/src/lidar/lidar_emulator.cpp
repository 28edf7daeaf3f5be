#include "wltcl/hardware/lidar/lidar_emulator.h"

#include <QUdpSocket>

#include <cmath>
#include <random>

#include "wltcl/core/simulation/rotating_scanner.h"
#include "wltcl/hardware/lidar/simulated_lakibeam.h"

namespace wltcl::hardware {
namespace {

constexpr double kRadiansPerDegree = M_PI / 180.0;

}  // namespace

LidarEmulator::LidarEmulator(const core::TriangleMesh& platformFrameScene, core::LidarMounting mounting, AngleSource angle,
                             Settings settings)
    : scene_(platformFrameScene), caster_(scene_), mounting_(mounting), angle_(std::move(angle)), settings_(settings) {}

LidarEmulator::LidarEmulator(const core::TriangleMesh& platformFrameScene, core::LidarMounting mounting, AngleSource angle)
    : LidarEmulator(platformFrameScene, mounting, std::move(angle), Settings{}) {}

LidarEmulator::~LidarEmulator() { stop(); }

void LidarEmulator::start(const QHostAddress& destination, quint16 port) {
    stop();
    running_ = true;
    sender_ = std::thread([this, destination, port] { run(destination, port); });
}

void LidarEmulator::stop() {
    running_ = false;
    if (sender_.joinable()) sender_.join();
}

void LidarEmulator::run(QHostAddress destination, quint16 port) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point started = Clock::now();
    const Eigen::Matrix3d mountingRotation = mounting_.rotationMatrix();
    std::mt19937_64 random(settings_.seed);
    std::normal_distribution<double> noise(0.0, settings_.rangeNoise);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    // The sensor clock and the PC clock tick together here; the receiver still has to map one
    // onto the other, because the sensor's clock starts wherever it likes.
    const auto momentOf = [&](std::uint64_t sensorUs) {
        return started + std::chrono::microseconds(static_cast<std::int64_t>(sensorUs - settings_.clockStartUs));
    };
    const auto profile = [&](double azimuthDegrees, std::uint64_t sensorUs) -> SimulatedLakibeam::Return {
        if (azimuthDegrees < settings_.validStartDegrees || azimuthDegrees > settings_.validEndDegrees) return {};
        const Eigen::Matrix3d platform = core::platformRotation(angle_(momentOf(sensorUs)) * kRadiansPerDegree);
        const Eigen::Vector3d origin = platform * mounting_.translation;
        const Eigen::Vector3d direction = platform * mountingRotation * core::lidarPoint(1.0, azimuthDegrees * kRadiansPerDegree);
        const core::RayHit hit = caster_.cast(origin.cast<float>(), direction.cast<float>(), 0.05f,
                                              static_cast<float>(settings_.maximumRange));
        if (!hit.hit || unit(random) < settings_.dropoutProbability) return {};
        const double range = std::max(0.0, hit.distance + noise(random));
        const float rssi = core::intensityOf(scene_.materials[hit.triangle], hit.normal.dot(direction.cast<float>()), random());
        return {range, static_cast<std::uint8_t>(std::clamp(rssi, 0.0f, 255.0f))};
    };
    SimulatedLakibeam sensor(profile, settings_.scanFrequencyHz);
    sensor.setClockUs(settings_.clockStartUs);
    QUdpSocket socket;
    double frequency = settings_.scanFrequencyHz;
    while (running_) {
        if (const double requested = scanFrequencyHz_.load(); requested > 0.0 && requested != frequency) {
            frequency = requested;
            sensor.setScanFrequency(frequency);
        }
        const std::vector<std::uint8_t> packet = sensor.nextPacket();
        // A packet leaves when its last point has been measured.
        std::this_thread::sleep_until(momentOf(sensor.clockUs()));
        if (silent_) continue;
        if (socket.writeDatagram(reinterpret_cast<const char*>(packet.data()), static_cast<qint64>(packet.size()), destination,
                                 port) == static_cast<qint64>(packet.size()))
            ++packetsSent_;
    }
}

}  // namespace wltcl::hardware
