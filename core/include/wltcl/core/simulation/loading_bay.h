#pragma once

#include <cstdint>
#include <optional>

#include "wltcl/core/measurement/measurement_model.h"
#include "wltcl/core/simulation/truck_scene.h"
#include "wltcl/core/world_frame/site_file.h"

namespace wltcl::core {

// The simulated loading bay behind the simulated devices: the yard with its four boards, a truck
// parked in it (or none), and the scanner platform beside the parking area, as in the dataset.
struct LoadingBay {
    YardSettings yard;
    ScannerSettings scanner;
    double headingDegrees = 0.0;                 // platform angle 0 direction about world z
    LidarMounting mounting;                       // the LiDAR's true pose on the platform
    Eigen::Isometry3d platformFromWorld = Eigen::Isometry3d::Identity();
    TruckScene scene;
    bool hasTruck = false;
};

// A bay with a random truck of the class (or an empty one) for the seed.
LoadingBay makeLoadingBay(std::uint64_t seed, std::optional<SizeClass> truck = SizeClass::Medium);

// The scene in the platform frame, for the LiDAR emulator.
TriangleMesh platformFrameMesh(const LoadingBay& bay);

// Commissions the bay as the engineer would: a fine sweep of the cleared yard (no truck, no
// clutter), a box
// of +-0.5 m drawn around each board, the reflector fit and the world frame. The result is a
// measured site, not the simulation's truth.
Site commissionSite(const LoadingBay& bay, std::uint64_t seed);

}  // namespace wltcl::core
