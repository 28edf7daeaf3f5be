#include "wltcl/core/simulation/truck_scene.h"

#include "wltcl/core/geometry/cloud_transform.h"

#include <algorithm>
#include <cmath>

#include "wltcl/core/common/input_error.h"

namespace wltcl::core {
namespace {

double uniform(std::mt19937_64& random, double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(random);
}

void addGroundAndBoards(TruckScene& scene, const YardSettings& yard) {
    const double margin = 20.0;
    const Eigen::Vector3f a(-margin, -margin, 0), b(yard.parkingLength + margin, -margin, 0),
        c(yard.parkingLength + margin, yard.parkingWidth + margin, 0), d(-margin, yard.parkingWidth + margin, 0);
    scene.mesh.addTriangle(a, b, c, Material::Asphalt, kPartNone);
    scene.mesh.addTriangle(a, c, d, Material::Asphalt, kPartNone);
    const double top = yard.boardThickness > 0.0 ? yard.boardThickness : 0.004;
    scene.reflectorCentres = {Eigen::Vector3d(0, 0, top), Eigen::Vector3d(yard.parkingLength, 0, top),
                              Eigen::Vector3d(yard.parkingLength, yard.parkingWidth, top),
                              Eigen::Vector3d(0, yard.parkingWidth, top)};
    for (const auto& centre : scene.reflectorCentres) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translate(centre);
        if (yard.boardThickness <= 0.0) {
            scene.mesh.addDisc(pose, yard.reflectorRadius, Material::Reflector);
            continue;
        }
        Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();
        plate.translate(centre - Eigen::Vector3d(0, 0, 0.5 * top));
        plate.rotate(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));  // the cylinder's axis up
        scene.mesh.addCylinder(plate, yard.reflectorRadius, top,
                               yard.boardEdgeReflective ? Material::Reflector : Material::Metal, kPartNone, 96);
        pose.translate(Eigen::Vector3d(0, 0, 0.0002));  // the foil on top
        scene.mesh.addDisc(pose, yard.reflectorRadius, Material::Reflector, kPartNone, 96);
    }
}

void addClutter(TruckScene& scene, const YardSettings& yard, std::mt19937_64& random) {
    auto box = [&](double x, double y, double sx, double sy, double sz, Material material) {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translate(Eigen::Vector3d(x, y, 0.5 * sz));
        scene.mesh.addBox(pose, {sx, sy, sz}, material);
    };
    // A lamp post and a shiny sign outside the parking area.
    box(uniform(random, 2, 14), -1.5, 0.15, 0.15, 6.0, Material::Metal);
    box(uniform(random, 2, 14), yard.parkingWidth + 3.0, 0.6, 0.05, 1.2, Material::Reflector);
    // Inside: a person beside the truck's near side, a pallet at an end, now and then.
    const Eigen::Vector3d centre = scene.pose.translation();
    const double sideGap = 0.5 * scene.spec.width + 0.6;
    if (uniform(random, 0, 1) < 0.5)
        box(centre.x() + uniform(random, -3, 3), std::min(yard.parkingWidth - 0.3, centre.y() + sideGap + 0.3),
            0.45, 0.35, 1.75, Material::Tarp);
    if (uniform(random, 0, 1) < 0.4)
        box(uniform(random, 0.7, 1.2), uniform(random, 0.8, yard.parkingWidth - 0.8), 1.2, 1.0,
            uniform(random, 0.4, 1.2), Material::Wood);
}

void addBox(TriangleMesh& mesh, const Eigen::Isometry3d& pose, const Eigen::Vector3d& centre,
            const Eigen::Vector3d& size, Material material) {
    Eigen::Isometry3d placed = pose;
    placed.translate(centre);
    mesh.addBox(placed, size, material);
}

// A vehicle parked close beside the truck (wider population): a plain box, partly in the crop.
void addNeighbour(TruckScene& scene, std::mt19937_64& random) {
    const double side = uniform(random, 0, 1) < 0.5 ? 1.0 : -1.0;
    const double gap = uniform(random, 0.4, 1.0), width = uniform(random, 1.8, 2.5);
    const double length = uniform(random, 4.5, 10.0), height = uniform(random, 1.5, 3.2);
    const double offset = side * (0.5 * scene.spec.width + scene.spec.wallThickness + gap + 0.5 * width);
    addBox(scene.mesh, scene.pose, {uniform(random, -2.0, 2.0), offset, 0.5 * height}, {length, width, height},
           Material::Paint);
}

}  // namespace

bool hasCompartment(ScanVariant variant) {
    return variant == ScanVariant::Standard || variant == ScanVariant::NoEnds || variant == ScanVariant::Box;
}

YardSettings sceneYard(const YardSettings& yard, std::mt19937_64& random) {
    if (yard.population != TruckPopulation::Wide) return yard;
    YardSettings wide = yard;
    wide.parkingLength = uniform(random, 15.0, 18.0);
    wide.parkingWidth = uniform(random, 4.0, 5.0);
    wide.reflectorRadius = uniform(random, 0.15, 0.2);
    wide.cropHighest = 4.0;
    return wide;
}

ScannerSettings sceneScanner(const YardSettings& yard, const ScannerSettings& scanner, std::mt19937_64& random) {
    if (yard.population != TruckPopulation::Wide) return scanner;
    ScannerSettings placed = scanner;
    const double distance = uniform(random, 1.0, 4.0);
    const bool beyondLeft = uniform(random, 0, 1) < 0.5;
    placed.position = Eigen::Vector3d(uniform(random, 0.0, yard.parkingLength),
                                      beyondLeft ? yard.parkingWidth + distance : -distance, 3.3);
    placed.headingDegrees = uniform(random, 0.0, 360.0);
    return placed;
}

const char* toString(ScanVariant variant) {
    switch (variant) {
        case ScanVariant::Standard: return "standard";
        case ScanVariant::NoEnds: return "no-ends";
        case ScanVariant::Box: return "box";
        case ScanVariant::Flatbed: return "flatbed";
        case ScanVariant::EmptyBay: return "empty-bay";
    }
    return "standard";
}

ScanVariant scanVariantFromString(const std::string& name) {
    if (name == "standard") return ScanVariant::Standard;
    if (name == "no-ends") return ScanVariant::NoEnds;
    if (name == "box") return ScanVariant::Box;
    if (name == "flatbed") return ScanVariant::Flatbed;
    if (name == "empty-bay") return ScanVariant::EmptyBay;
    throw InputError("unknown variant '" + name + "' (expected standard, no-ends, box, flatbed or empty-bay)");
}

TruckScene makeTruckScene(SizeClass size, BodyType body, const YardSettings& yard,
                          std::mt19937_64& random, bool flatbed) {
    TruckScene scene;
    scene.size = size;
    scene.spec = randomTruck(size, body, random, yard.population);
    scene.spec.flatbed = flatbed;
    const auto& s = scene.spec;
    const bool wide = yard.population == TruckPopulation::Wide;
    const double cabSide = uniform(random, 0, 1) < 0.5 ? 1.0 : -1.0;
    // Wider bays: up to 15 deg, as far as the whole vehicle still fits across the parking area.
    const double overall = s.length + 2 * s.wallThickness + s.cabGap + s.cabLength;
    const double fits = std::asin(std::clamp((yard.parkingWidth - s.width - 0.4) / overall, 0.0, 1.0)) * 180.0 / M_PI;
    const double maximumYaw = wide ? std::min(15.0, fits) : 4.0;
    const double yaw = uniform(random, -maximumYaw, maximumYaw) * M_PI / 180.0;
    // Centre the whole vehicle (compartment and cab) in the parking area, give or take.
    const double frontOverhang = s.wallThickness + s.cabGap + s.cabLength;
    const double vehicleCentre = 0.5 * yard.parkingLength + uniform(random, -0.4, 0.4);
    const double compartmentCentre = vehicleCentre - cabSide * 0.5 * frontOverhang;
    scene.pose = Eigen::Isometry3d::Identity();
    scene.pose.translate(Eigen::Vector3d(compartmentCentre, 0.5 * yard.parkingWidth + uniform(random, -0.3, 0.3), 0));
    scene.pose.rotate(Eigen::AngleAxisd(yaw + (cabSide > 0 ? 0.0 : M_PI), Eigen::Vector3d::UnitZ()));
    // A bay sloped by 1-2 deg under a world frame the boards made level: the truck pitches.
    if (wide && uniform(random, 0, 1) < 0.3)
        scene.pose.rotate(Eigen::AngleAxisd(uniform(random, 1.0, 2.0) * M_PI / 180.0 * (uniform(random, 0, 1) < 0.5 ? 1 : -1),
                                            Eigen::Vector3d::UnitY()));
    scene.truth = truckTruth(s, scene.pose);
    addGroundAndBoards(scene, yard);
    scene.mesh.append(buildTruckMesh(s, scene.pose));
    if (wide && uniform(random, 0, 1) < 0.3) addNeighbour(scene, random);
    if (yard.clutter) addClutter(scene, yard, random);
    return scene;
}

Eigen::Isometry3d platformFromWorldOf(const ScannerSettings& scanner, double headingDegrees) {
    const double heading = headingDegrees * M_PI / 180.0;
    const Eigen::Vector3d x(std::cos(heading), std::sin(heading), 0.0), y = Eigen::Vector3d::UnitZ();
    Eigen::Matrix3d worldAxes;  // the platform axes in world coordinates, as columns
    worldAxes.col(0) = x;
    worldAxes.col(1) = y;
    worldAxes.col(2) = x.cross(y);
    Eigen::Isometry3d worldFromPlatform = Eigen::Isometry3d::Identity();
    worldFromPlatform.linear() = worldAxes;
    worldFromPlatform.translation() = scanner.position;
    return worldFromPlatform.inverse();
}

TruckScene makeEmptyYard(const YardSettings& yard, std::mt19937_64& random) {
    TruckScene scene;
    scene.pose = Eigen::Isometry3d::Identity();
    scene.pose.translate(Eigen::Vector3d(0.5 * yard.parkingLength, 0.5 * yard.parkingWidth, 0.0));
    addGroundAndBoards(scene, yard);
    if (yard.clutter) addClutter(scene, yard, random);
    return scene;
}

TruckScene makeBayWithoutTruck(const YardSettings& yard, std::mt19937_64& random) {
    TruckScene scene = makeEmptyYard(yard, random);
    const double x = uniform(random, 3.0, yard.parkingLength - 7.0), y = 0.5 * yard.parkingWidth;
    const Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    // A car: body and cabin.
    addBox(scene.mesh, at, {x, y, 0.55}, {4.5, 1.8, 0.8}, Material::Paint);
    addBox(scene.mesh, at, {x - 0.2, y, 1.2}, {2.4, 1.6, 0.5}, Material::Paint);
    // A working machine (a forklift or a wheel loader): a chassis, a cab cage, a mast.
    const double mx = x + uniform(random, 4.0, 6.0);
    addBox(scene.mesh, at, {mx, y, 0.7}, {2.6, 1.3, 1.0}, Material::Metal);
    addBox(scene.mesh, at, {mx - 0.3, y, 1.7}, {1.2, 1.2, 1.0}, Material::Metal);
    addBox(scene.mesh, at, {mx + 1.4, y, 1.4}, {0.15, 1.0, 2.8}, Material::Metal);
    return scene;
}

Cloud scanScene(const TruckScene& scene, const ScannerSettings& scanner, const Eigen::Isometry3d& platformFromWorld,
                std::uint64_t seed) {
    const RayCaster caster(scene.mesh);
    return transformCloud(scanSweep(caster, scene.mesh, scanner, seed), platformFromWorld);
}

Cloud scanVehicle(const TruckScene& scene, ScanVariant variant, const YardSettings& yard,
                  const ScannerSettings& scanner, std::uint64_t seed) {
    const RayCaster caster(scene.mesh);
    const Eigen::Vector3f forward = scene.truth.forward.cast<float>();
    const bool noEnds = variant == ScanVariant::NoEnds;
    std::mt19937_64 random(seed ^ 0xD1B54A32D192ED03ull);
    // Uneven density: a smooth random field over the ground keeps 15-100 % of the points.
    const double phaseX = uniform(random, 0, 2 * M_PI), phaseY = uniform(random, 0, 2 * M_PI);
    const double waveX = uniform(random, 0.4, 1.2), waveY = uniform(random, 0.6, 1.6);
    const HitFilter keep = [&](const ScanHit& hit, std::uint64_t bits) {
        const Eigen::Vector3f& p = hit.point;
        if (p.x() < 0 || p.x() > yard.parkingLength || p.y() < 0 || p.y() > yard.parkingWidth ||
            p.z() < yard.cropLowest || p.z() > yard.cropHighest)
            return false;
        if (!noEnds) return true;
        if (std::abs(hit.normal.dot(forward)) > 0.7) return false;
        const double field = 0.5 + 0.25 * (std::sin(waveX * p.x() + phaseX) + std::sin(waveY * p.z() * 3 + phaseY));
        const double u = static_cast<double>(bits & 0xFFFF) / 65535.0;
        return u < 0.15 + 0.85 * field;
    };
    return scanSweep(caster, scene.mesh, scanner, seed, keep);
}

}  // namespace wltcl::core
