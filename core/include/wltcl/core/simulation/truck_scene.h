#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

#include "wltcl/core/simulation/rotating_scanner.h"
#include "wltcl/core/simulation/truck_model.h"

namespace wltcl::core {

// How a dataset scene is scanned.
enum class ScanVariant {
    Standard,  // fence trucks, every face visible to the scanner
    NoEnds,    // fence trucks without front and rear faces and with uneven density, like the
               // public data the paper evaluated on
    Box,       // box-body trucks (vans)
    Flatbed,   // trucks with a floor but no fences and no gate: "no compartment"
    EmptyBay,  // no truck: a car and a machine in the bay: "no compartment"
};

// Whether a variant's scenes hold a compartment to locate.
bool hasCompartment(ScanVariant variant);

const char* toString(ScanVariant variant);
// Throws InputError for an unknown name.
ScanVariant scanVariantFromString(const std::string& name);

// The loading bay: a parking area on flat ground with round reflective boards at its corners
// P1 (origin), P2 (along the length), P3, P4 (along the width), the scanner beside it.
struct YardSettings {
    double parkingLength = 16.0;   // X_max
    double parkingWidth = 4.5;     // Y_max
    double reflectorRadius = 0.2;
    // 0: a foil disc 4 mm above the ground. Otherwise a plate this thick lying on the ground (its
    // side wall, bright or dull, is what rays at grazing incidence hit first).
    double boardThickness = 0.0;
    bool boardEdgeReflective = false;
    double cropLowest = 0.3;       // Z_min of the parking-area crop
    double cropHighest = 3.0;      // Z_max: 0.3 m below the 3.3 m scanner
    bool clutter = true;           // people and pallets beside the truck, a pole outside
    TruckPopulation population = TruckPopulation::Classic;
};

// The wider bay of issue 11 for one scene: a 15-18 m x 4-5 m parking area cropped up to 4 m (vans
// stand up to 4 m), with the scanner 1-4 m beside either long side anywhere along it, at any
// platform heading. Classic settings are returned unchanged.
YardSettings sceneYard(const YardSettings& yard, std::mt19937_64& random);
ScannerSettings sceneScanner(const YardSettings& yard, const ScannerSettings& scanner, std::mt19937_64& random);

struct TruckScene {
    TruckSpec spec;
    SizeClass size = SizeClass::Medium;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    TruckTruth truth;
    std::array<Eigen::Vector3d, 4> reflectorCentres;
    TriangleMesh mesh;  // ground, boards, truck, clutter
};

// A random truck of the class, parked with a small offset and yaw, cab towards +x or -x.
TruckScene makeTruckScene(SizeClass size, BodyType body, const YardSettings& yard,
                          std::mt19937_64& random, bool flatbed = false);

// The scanner's platform frame O in the world: origin at the scanner, y up (the rotation axis),
// x horizontal at headingDegrees from world X, z = x cross y (calibration.md's convention).
Eigen::Isometry3d platformFromWorldOf(const ScannerSettings& scanner, double headingDegrees);

// The loading bay with nothing parked: ground, the four boards, clutter (for the site set-up).
TruckScene makeEmptyYard(const YardSettings& yard, std::mt19937_64& random);

// The bay with a car and a working machine parked in it and no truck.
TruckScene makeBayWithoutTruck(const YardSettings& yard, std::mt19937_64& random);

// Scans the whole scene, uncropped, and returns it in the platform frame (a raw site sweep).
Cloud scanScene(const TruckScene& scene, const ScannerSettings& scanner, const Eigen::Isometry3d& platformFromWorld,
                std::uint64_t seed);

// Scans the scene and cuts the result to the parking area (the vehicle cloud of the paper).
Cloud scanVehicle(const TruckScene& scene, ScanVariant variant, const YardSettings& yard,
                  const ScannerSettings& scanner, std::uint64_t seed);

}  // namespace wltcl::core
