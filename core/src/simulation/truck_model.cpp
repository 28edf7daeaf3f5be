#include "wltcl/core/simulation/truck_model.h"

#include <algorithm>

namespace wltcl::core {
namespace {

double uniform(std::mt19937_64& random, double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random);
}

Eigen::Isometry3d at(const Eigen::Isometry3d& pose, double x, double y, double z) {
    Eigen::Isometry3d placed = pose;
    placed.translate(Eigen::Vector3d(x, y, z));
    return placed;
}

// A box given by its extent in truck coordinates.
void addSpan(TriangleMesh& mesh, const Eigen::Isometry3d& pose, const Eigen::Vector3d& low,
             const Eigen::Vector3d& high, Material material, std::uint16_t part) {
    const Eigen::Vector3d centre = 0.5 * (low + high);
    mesh.addBox(at(pose, centre.x(), centre.y(), centre.z()), high - low, material, part);
}

void addSideFence(TriangleMesh& mesh, const TruckSpec& s, const Eigen::Isometry3d& pose, double side) {
    const double x0 = -0.5 * s.length - s.wallThickness, x1 = 0.5 * s.length + s.wallThickness;
    const double y0 = side * 0.5 * s.width, y1 = y0 + side * s.wallThickness;
    const double bottom = s.floorHeight - s.floorThickness;
    const double top = s.floorHeight + s.height - (side < 0 ? s.rightFenceDrop : 0.0);
    const Material material = s.body == BodyType::Box ? Material::Paint : Material::Metal;
    if (!s.slatted) {
        addSpan(mesh, pose, {x0, std::min(y0, y1), bottom}, {x1, std::max(y0, y1), top}, material,
                kPartSideFence);
        return;
    }
    // Slats from the top down, so the top rail always closes the fence.
    const double slat = 0.12, gap = 0.06;
    for (double z = top; z > s.floorHeight + 0.02; z -= slat + gap)
        addSpan(mesh, pose, {x0, std::min(y0, y1), std::max(bottom, z - slat)},
                {x1, std::max(y0, y1), z}, Material::Wood, kPartSideFence);
    addSpan(mesh, pose, {x0, std::min(y0, y1), bottom}, {x1, std::max(y0, y1), s.floorHeight + 0.05},
            Material::Wood, kPartSideFence);
}

void addCargo(TriangleMesh& mesh, const TruckSpec& s, const Eigen::Isometry3d& pose) {
    std::mt19937_64 random(s.cargoSeed);
    for (int i = 0; i < s.cargoItems; ++i) {
        const double length = uniform(random, 0.4, std::min(1.6, 0.4 * s.length));
        const double width = uniform(random, 0.4, 0.8 * s.width);
        const double height = uniform(random, 0.2, s.height * s.cargoHeightFactor);
        const bool againstRear = i == 0 && s.cargoAgainstRear;
        const double x = againstRear ? -0.5 * s.length + 0.5 * length
                                     : uniform(random, -0.5 * s.length + 0.5 * length, 0.5 * s.length - 0.5 * length);
        const double y = uniform(random, -0.5 * s.width + 0.5 * width, 0.5 * s.width - 0.5 * width);
        addSpan(mesh, pose, {x - 0.5 * length, y - 0.5 * width, s.floorHeight},
                {x + 0.5 * length, y + 0.5 * width, s.floorHeight + height}, Material::Cargo,
                kPartCargo);
    }
}

void addCabAndChassis(TriangleMesh& mesh, const TruckSpec& s, const Eigen::Isometry3d& pose) {
    const double outerWidth = s.width + 2 * s.wallThickness;
    const double cabStart = 0.5 * s.length + s.wallThickness + s.cabGap;
    const double cabWidth = s.cabWidth > 0.0 ? s.cabWidth : std::min(2.5, outerWidth);
    addSpan(mesh, pose, {cabStart, -0.5 * cabWidth, 0.55}, {cabStart + s.cabLength, 0.5 * cabWidth, s.cabHeight},
            Material::Paint, kPartCab);
    const double frameLength = cabStart + s.cabLength + 0.5 * s.length;
    for (double y : {-0.45, 0.35})
        addSpan(mesh, pose, {-0.5 * s.length, y, 0.7}, {-0.5 * s.length + frameLength, y + 0.1, 0.95},
                Material::Metal, kPartChassis);
    const double wheelRadius = std::min(0.52, 0.5 * (s.floorHeight - s.floorThickness));
    const double wheelX[] = {cabStart + 0.5 * s.cabLength, -0.25 * s.length, -0.25 * s.length - 1.3};
    const int wheelCount = s.length > 7.0 ? 3 : 2;
    for (int i = 0; i < wheelCount; ++i)
        for (double side : {-1.0, 1.0}) {
            const double y = side * (0.5 * cabWidth - 0.2);
            mesh.addCylinder(at(pose, wheelX[i], y, wheelRadius), wheelRadius, 0.35, Material::Rubber,
                             kPartWheel);
        }
}

}  // namespace

const char* toString(BodyType type) { return type == BodyType::Fence ? "fence" : "box"; }

const char* toString(SizeClass size) {
    return size == SizeClass::Small ? "small" : size == SizeClass::Medium ? "medium" : "large";
}

SizeClass sizeClassOf(double length) {
    return length < 6.0 ? SizeClass::Small : length < 9.0 ? SizeClass::Medium : SizeClass::Large;
}

// The classic population, as the locator was designed on it.
TruckSpec randomClassicTruck(SizeClass size, BodyType body, std::mt19937_64& random);

namespace {

// No truck cab is lower than this.
constexpr double kLowestCab = 2.0;

// Cabs a few centimetres narrower than the body are common too: the cab's side wall then stands
// just inside the fence's outer face, where cargo above the fences would stand. Drawn from a
// stream of its own so that every other draw of a development seed stays as it was.
void narrowTheCab(TruckSpec& s) {
    std::mt19937_64 random(s.cargoSeed ^ 0x9e3779b97f4a7c15ULL);
    if (uniform(random, 0, 1) >= 0.3) return;
    const double outerWidth = s.width + 2 * s.wallThickness;
    const double bodyCab = s.cabWidth > 0.0 ? s.cabWidth : std::min(2.5, outerWidth);
    s.cabWidth = bodyCab - 2 * uniform(random, 0.02, 0.12);
}

// The wider population's draws on top of a classic truck (docs/simulation.md, issue 11).
void widen(TruckSpec& s, SizeClass size, std::mt19937_64& random) {
    auto chance = [&](double p) { return uniform(random, 0, 1) < p; };
    s.floorHeight = uniform(random, 0.9, 1.45);
    if (s.body == BodyType::Fence) {
        s.height = chance(0.35) ? uniform(random, 1.2, 1.8) : uniform(random, 0.4, 1.3);
        s.rearGate = chance(0.6);
        s.headboardExtra = chance(0.35) ? uniform(random, 0.1, 0.7) : 0.0;
        s.cargoItems = static_cast<int>(uniform(random, 0, 9));
        s.cargoHeightFactor = chance(0.3) ? 1.4 : 1.0;
        s.cargoAgainstRear = s.cargoItems > 0 && chance(0.3);
        s.rightFenceDrop = chance(0.2) ? uniform(random, -0.12, 0.12) : 0.0;
        s.cabGap = uniform(random, 0.01, 0.3);
        const double fenceTop = s.floorHeight + s.height;
        // Cabs as high as the fence tops, and as wide as the body, are common; no truck cab is
        // lower than 2 m.
        s.cabHeight = chance(0.3) ? std::max(kLowestCab, fenceTop + uniform(random, -0.05, 0.05))
                                  : uniform(random, 2.3, 3.1);
        s.cabWidth = chance(0.4) ? s.width + 2 * s.wallThickness : 0.0;
        narrowTheCab(s);
    } else {
        // Box vans of 3.0-4.0 m: the roof is often at or above the scanner.
        const double top = uniform(random, 3.0, 4.0);
        s.height = top - s.floorHeight;
        s.cabHeight = std::min(uniform(random, 2.3, 3.0), top - 0.2);
        s.cabWidth = chance(0.4) ? s.width + 2 * s.wallThickness : 0.0;
    }
    (void)size;
}

}  // namespace

TruckSpec randomTruck(SizeClass size, BodyType body, std::mt19937_64& random, TruckPopulation population) {
    TruckSpec s = randomClassicTruck(size, body, random);
    if (population == TruckPopulation::Wide) widen(s, size, random);
    return s;
}

TruckSpec randomClassicTruck(SizeClass size, BodyType body, std::mt19937_64& random) {
    TruckSpec s;
    s.body = body;
    switch (size) {
        case SizeClass::Small:
            s.length = uniform(random, 3.6, 5.8);
            s.width = uniform(random, 1.75, 2.2);
            s.floorHeight = uniform(random, 0.85, 1.1);
            s.cabHeight = uniform(random, 2.1, 2.5);
            s.cabLength = uniform(random, 1.4, 1.8);
            break;
        case SizeClass::Medium:
            s.length = uniform(random, 6.1, 8.9);
            s.width = uniform(random, 2.1, 2.45);
            s.floorHeight = uniform(random, 1.0, 1.3);
            s.cabHeight = uniform(random, 2.5, 3.0);
            s.cabLength = uniform(random, 1.7, 2.1);
            break;
        case SizeClass::Large:
            s.length = uniform(random, 9.1, 12.8);
            s.width = uniform(random, 2.3, 2.5);
            s.floorHeight = uniform(random, 1.15, 1.4);
            s.cabHeight = uniform(random, 2.8, 3.1);
            s.cabLength = uniform(random, 1.9, 2.3);
            break;
    }
    s.floorThickness = uniform(random, 0.08, 0.18);
    if (body == BodyType::Fence) {
        s.height = uniform(random, 0.4, size == SizeClass::Small ? 0.8 : 1.2);
        s.wallThickness = uniform(random, 0.025, 0.05);
        s.slatted = uniform(random, 0, 1) < 0.4;
        s.rearGate = uniform(random, 0, 1) < 0.6;
        s.headboardExtra = uniform(random, 0, 1) < 0.3 ? uniform(random, 0.1, 0.5) : 0.0;
        s.cargoItems = static_cast<int>(uniform(random, 0, 4));
    } else {
        // The roof must stay below the parking-area crop (3.0 m) to be seen from 3.3 m.
        s.height = std::min(uniform(random, 1.4, 2.1), 2.9 - s.floorHeight);
        s.wallThickness = 0.05;
        s.rearGate = true;
        // Van bodies stand above the cab roof.
        s.cabHeight = std::min(s.cabHeight, s.floorHeight + s.height - uniform(random, 0.25, 0.6));
    }
    s.cargoSeed = static_cast<std::uint32_t>(random());
    return s;
}

TriangleMesh buildTruckMesh(const TruckSpec& s, const Eigen::Isometry3d& pose) {
    TriangleMesh mesh;
    const double t = s.wallThickness;
    const double halfLength = 0.5 * s.length, halfWidth = 0.5 * s.width;
    const double top = s.floorHeight + s.height;
    addSpan(mesh, pose, {-halfLength - t, -halfWidth - t, s.floorHeight - s.floorThickness},
            {halfLength + t, halfWidth + t, s.floorHeight}, Material::Wood, kPartFloor);
    if (!s.flatbed) {
        addSideFence(mesh, s, pose, 1.0);
        addSideFence(mesh, s, pose, -1.0);
    }
    const Material wall = s.body == BodyType::Box ? Material::Paint : Material::Metal;
    addSpan(mesh, pose, {halfLength, -halfWidth - t, s.floorHeight},
            {halfLength + t, halfWidth + t, top + s.headboardExtra}, wall, kPartHeadboard);
    if (s.rearGate && !s.flatbed)
        addSpan(mesh, pose, {-halfLength - t, -halfWidth - t, s.floorHeight - s.floorThickness},
                {-halfLength, halfWidth + t, top}, wall, kPartRearGate);
    if (s.body == BodyType::Box)
        addSpan(mesh, pose, {-halfLength - t, -halfWidth - t, top}, {halfLength + t, halfWidth + t, top + t},
                Material::Paint, kPartSideFence);
    addCabAndChassis(mesh, s, pose);
    if (s.body == BodyType::Fence) addCargo(mesh, s, pose);
    return mesh;
}

TruckTruth truckTruth(const TruckSpec& s, const Eigen::Isometry3d& pose) {
    TruckTruth truth;
    const bool box = s.body == BodyType::Box;
    const double halfLength = 0.5 * s.length + (box ? s.wallThickness : 0.0);
    const double halfWidth = 0.5 * s.width + (box ? s.wallThickness : 0.0);
    const double bottom = box ? s.floorHeight - s.floorThickness : s.floorHeight;
    const double top = s.floorHeight + s.height + (box ? s.wallThickness : 0.0);
    // K1..K8: front-left-bottom, front-right-bottom, rear-right-bottom, rear-left-bottom, then top
    // (each top corner at its own fence's top).
    const double xs[4] = {halfLength, halfLength, -halfLength, -halfLength};
    const double ys[4] = {halfWidth, -halfWidth, -halfWidth, halfWidth};
    for (int i = 0; i < 8; ++i) {
        const double cornerTop = ys[i % 4] < 0 ? top - s.rightFenceDrop : top;
        truth.keyPoints[static_cast<std::size_t>(i)] =
            pose * Eigen::Vector3d(xs[i % 4], ys[i % 4], i < 4 ? bottom : cornerTop);
    }
    truth.length = 2 * halfLength;
    truth.width = 2 * halfWidth;
    truth.height = top - bottom;
    truth.forward = pose.linear() * Eigen::Vector3d::UnitX();
    return truth;
}

}  // namespace wltcl::core
