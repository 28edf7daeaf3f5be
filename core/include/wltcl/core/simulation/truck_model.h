#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "wltcl/core/simulation/triangle_mesh.h"

namespace wltcl::core {

enum class BodyType { Fence, Box };
enum class SizeClass { Small, Medium, Large };  // compartment length < 6 m, 6-9 m, >= 9 m

const char* toString(BodyType type);
const char* toString(SizeClass size);
SizeClass sizeClassOf(double compartmentLength);

// Part ids carried by the mesh triangles, so hits can be told apart.
enum TruckPart : std::uint16_t {
    kPartNone = 0,
    kPartFloor = 1,
    kPartSideFence = 2,
    kPartHeadboard = 3,
    kPartRearGate = 4,
    kPartCab = 5,
    kPartChassis = 6,
    kPartWheel = 7,
    kPartCargo = 8,
};

// A procedural truck, in its own frame: x forward (towards the cab), y left, z up, the origin on
// the ground under the centre of the compartment.
struct TruckSpec {
    BodyType body = BodyType::Fence;
    double length = 6.0;          // inner compartment length
    double width = 2.3;           // inner width
    double height = 0.8;          // inner fence height above the floor (box: inner height)
    double floorHeight = 1.2;     // top of the floor above the ground
    double floorThickness = 0.12;
    double wallThickness = 0.04;  // fences, headboard, gate; box walls
    bool slatted = false;         // side fences of horizontal slats with gaps
    bool rearGate = true;
    double headboardExtra = 0.0;  // headboard above the fence top
    double cabLength = 1.8;
    double cabHeight = 2.6;       // cab roof above the ground
    double cabGap = 0.15;
    int cargoItems = 0;
    std::uint32_t cargoSeed = 0;
    // The wider population (TruckPopulation::Wide) also draws these.
    double cargoHeightFactor = 1.1;  // cargo stands up to this times the fence height
    bool cargoAgainstRear = false;   // one cargo row stands against the rear gate
    double rightFenceDrop = 0.0;     // the right fence is this much lower than the left
    double cabWidth = 0.0;           // 0: min(2.5 m, the body's outer width)
    bool flatbed = false;            // no side fences and no gate: not a compartment
};

// Which trucks are drawn: the classic population the locator was designed on, or the wider one
// of issue 11 (tall fences and headboards, cabs as high and as wide as the fences, up to 8 cargo
// items standing above the fences or against the gate, fences of different heights, vans of
// 3.3-4 m whose roof the scanner does not see).
enum class TruckPopulation { Classic, Wide };

// Ground truth of one truck placed in the world.
struct TruckTruth {
    // K1..K8 (kKeyPointLabels order) in the world frame. Fence trucks: the inner compartment
    // corners (floor top and fence top). Box trucks: the outer corners of the cargo box.
    std::array<Eigen::Vector3d, 8> keyPoints;
    double length = 0.0, width = 0.0, height = 0.0;
    Eigen::Vector3d forward = Eigen::Vector3d::UnitX();
};

// Draws a plausible truck of the given class and body type.
TruckSpec randomTruck(SizeClass size, BodyType body, std::mt19937_64& random,
                      TruckPopulation population = TruckPopulation::Classic);

// The truck's triangles, placed in the world by pose (truck frame -> world).
TriangleMesh buildTruckMesh(const TruckSpec& spec, const Eigen::Isometry3d& pose);
TruckTruth truckTruth(const TruckSpec& spec, const Eigen::Isometry3d& pose);

}  // namespace wltcl::core
