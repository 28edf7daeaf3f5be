#pragma once

#include <QHostAddress>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "wltcl/core/simulation/loading_bay.h"
#include "wltcl/hardware/lidar/lakibeam_http_stub.h"
#include "wltcl/hardware/lidar/lidar_emulator.h"
#include "wltcl/hardware/plc/plc_emulator.h"

namespace wltcl::hardware {

// The embedded default and the test bed: a simulated loading bay with its PLC (Modbus TCP) and
// its LiDAR (MSOP over UDP, configured over HTTP), the LiDAR reading the platform angle from the
// PLC emulator. The
// same code runs in `wltcl-sim`, in the GUI without hardware, and in-process in tests; ports
// are configurable and port 0 picks free ones, so tests run in parallel.
class SimulatedDevices {
public:
    struct Settings {
        std::uint64_t seed = 1;
        std::optional<core::SizeClass> truck = core::SizeClass::Medium;  // none: an empty bay
        std::optional<core::MeshTruck> meshTruck;  // parked instead of a generated truck
        std::string plcAddress = "127.0.0.1";
        int plcPort = 0;
        QHostAddress lidarDestination = QHostAddress::LocalHost;
        quint16 lidarPort = 2368;
        LidarEmulator::Settings lidar;
        quint16 lidarHttpPort = 0;   // the LiDAR's configuration web server (0: a free port)
        bool laserEnabled = true;    // a unit can arrive with its laser off
    };

    SimulatedDevices();
    ~SimulatedDevices();

    // Builds the bay and starts both devices; false with the reason in error().
    bool start(const Settings& settings);
    void stop();

    const std::string& error() const { return error_; }
    int plcPort() const { return plc_ ? plc_->port() : 0; }
    quint16 lidarHttpPort() const { return http_ ? http_->port() : 0; }
    PlcEmulator& plc() { return *plc_; }
    LidarEmulator& lidar() { return *lidar_; }
    const core::LoadingBay& bay() const { return bay_; }

private:
    core::LoadingBay bay_;
    std::unique_ptr<PlcEmulator> plc_;
    std::unique_ptr<LidarEmulator> lidar_;
    std::unique_ptr<LakibeamHttpStub> http_;  // the laser follows its laser_enable
    std::string error_;
};

}  // namespace wltcl::hardware
