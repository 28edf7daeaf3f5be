#pragma once

#include <QHostAddress>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>

#include "wltcl/core/measurement/measurement_model.h"
#include "wltcl/core/simulation/ray_caster.h"
#include "wltcl/core/simulation/triangle_mesh.h"

namespace wltcl::hardware {

// The Lakibeam 1 on its platform in a simulated loading bay: in real time it sends MSOP
// packets over UDP whose ranges come from ray-casting the scene through the true measurement
// model, at the platform angle it reads, per point, from the PLC emulator. The sensor streams
// from start() to stop(), whether or not anyone sweeps, as the real one does.
class LidarEmulator {
public:
    struct Settings {
        double scanFrequencyHz = 25.0;           // 0.25 deg per point
        double validStartDegrees = 45.0, validEndDegrees = 315.0;  // outside: the blind sector, no return
        double rangeNoise = 0.010;
        double dropoutProbability = 0.01;
        double maximumRange = 25.0;
        std::uint64_t clockStartUs = 0;          // the free-running sensor clock at start()
        std::uint64_t seed = 1;
    };
    // The platform angle in degrees at a moment (PlcEmulator::angleDegreesAt).
    using AngleSource = std::function<double(std::chrono::steady_clock::time_point)>;

    // `platformFrameScene` is the scene in the platform frame (y up, the rotation axis);
    // `mounting` is the sensor's true pose on the platform.
    LidarEmulator(const core::TriangleMesh& platformFrameScene, core::LidarMounting mounting, AngleSource angle,
                  Settings settings);
    LidarEmulator(const core::TriangleMesh& platformFrameScene, core::LidarMounting mounting, AngleSource angle);
    ~LidarEmulator();
    LidarEmulator(const LidarEmulator&) = delete;
    LidarEmulator& operator=(const LidarEmulator&) = delete;

    void start(const QHostAddress& destination, quint16 port);
    void stop();
    // A pulled cable or a stopped laser: nothing is sent while silent.
    void setSilent(bool silent) { silent_ = silent; }
    // A new scan frequency (PUT scanfreq), taken from the next packet on.
    void setScanFrequency(double hz) { scanFrequencyHz_ = hz; }
    std::uint64_t packetsSent() const { return packetsSent_.load(); }

private:
    void run(QHostAddress destination, quint16 port);

    core::TriangleMesh scene_;
    core::RayCaster caster_;
    core::LidarMounting mounting_;
    AngleSource angle_;
    Settings settings_;
    std::thread sender_;
    std::atomic<bool> running_{false}, silent_{false};
    std::atomic<std::uint64_t> packetsSent_{0};
    std::atomic<double> scanFrequencyHz_{0.0};
};

}  // namespace wltcl::hardware
