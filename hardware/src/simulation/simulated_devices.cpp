#include "wltcl/hardware/simulation/simulated_devices.h"

namespace wltcl::hardware {

SimulatedDevices::SimulatedDevices() = default;

SimulatedDevices::~SimulatedDevices() { stop(); }

bool SimulatedDevices::start(const Settings& settings) {
    stop();
    bay_ = settings.meshTruck ? core::makeLoadingBay(settings.seed, *settings.meshTruck)
                              : core::makeLoadingBay(settings.seed, settings.truck);
    plc_ = std::make_unique<PlcEmulator>();
    if (!plc_->start(settings.plcAddress, settings.plcPort)) {
        error_ = "simulated PLC: " + plc_->error();
        plc_.reset();
        return false;
    }
    PlcEmulator* plc = plc_.get();
    lidar_ = std::make_unique<LidarEmulator>(
        core::platformFrameMesh(bay_), bay_.mounting,
        [plc](std::chrono::steady_clock::time_point time) { return plc->angleDegreesAt(time); }, settings.lidar);
    LakibeamHttpStub::State configuration;
    configuration.laserEnabled = settings.laserEnabled;
    configuration.scanFrequencyHz = static_cast<int>(settings.lidar.scanFrequencyHz);
    configuration.hostAddress = settings.lidarDestination.toString();
    configuration.hostPort = settings.lidarPort;
    http_ = std::make_unique<LakibeamHttpStub>(configuration);
    if (!http_->start(settings.lidarHttpPort)) {
        error_ = "simulated LiDAR web server: " + http_->error().toStdString();
        stop();
        return false;
    }
    LidarEmulator* lidar = lidar_.get();
    lidar->setSilent(!settings.laserEnabled);
    http_->onChange([lidar](const LakibeamHttpStub::State& state) {
        lidar->setSilent(!state.laserEnabled);
        lidar->setScanFrequency(state.scanFrequencyHz);
    });
    lidar_->start(settings.lidarDestination, settings.lidarPort);
    return true;
}

void SimulatedDevices::stop() {
    http_.reset();  // first: it switches the laser
    if (lidar_) lidar_->stop();  // first: it reads the PLC emulator
    lidar_.reset();
    if (plc_) plc_->stop();
    plc_.reset();
}

}  // namespace wltcl::hardware
