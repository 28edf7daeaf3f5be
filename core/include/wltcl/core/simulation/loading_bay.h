#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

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
    bool truthKnown = true;  // false for a mesh truck given without its key points
};

// A truck from a mesh file (third-party geometry our generator did not make), parked in the bay.
struct MeshTruck {
    TriangleMesh mesh;                                    // in the mesh's own frame, z up
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // mesh frame -> world
    std::optional<TruckTruth> truth;                      // in the world frame, when known
};

// Reads a mesh truck: the glTF file (nodes named in `hiddenNodes` left out, e.g. a tarpaulin), the
// parking pose "X,Y,YAW" (metres and degrees in the world frame; empty: the parking area's centre,
// yaw 0), and optionally a truth file, JSON {"keypoints": [[x, y, z] x 8 in the mesh frame, K1..K8,
// front at the cab]}. Throws InputError naming the file, the option or the field.
MeshTruck loadMeshTruck(const std::filesystem::path& mesh, const std::vector<std::string>& hiddenNodes,
                        const std::string& pose, const std::filesystem::path& truth, const YardSettings& yard);

// A bay with a random truck of the class (or an empty one) for the seed.
LoadingBay makeLoadingBay(std::uint64_t seed, std::optional<SizeClass> truck = SizeClass::Medium);

// The same bay with a mesh truck parked in it instead of a generated one.
LoadingBay makeLoadingBay(std::uint64_t seed, const MeshTruck& truck);

// The scene in the platform frame, for the LiDAR emulator.
TriangleMesh platformFrameMesh(const LoadingBay& bay);

// Commissions the bay as the engineer would: a fine sweep of the cleared yard (no truck, no
// clutter), a box
// of +-0.5 m drawn around each board, the reflector fit and the world frame. The result is a
// measured site, not the simulation's truth.
Site commissionSite(const LoadingBay& bay, std::uint64_t seed);

}  // namespace wltcl::core
