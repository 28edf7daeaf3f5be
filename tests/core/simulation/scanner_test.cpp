#include <gtest/gtest.h>

#include <cmath>

#include "wltcl/core/simulation/rotating_scanner.h"
#include "wltcl/core/simulation/truck_scene.h"

namespace wltcl::core {
namespace {

TriangleMesh unitBoxAt(const Eigen::Vector3d& centre) {
    TriangleMesh mesh;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translate(centre);
    mesh.addBox(pose, Eigen::Vector3d::Ones(), Material::Metal);
    return mesh;
}

TEST(RayCasterTest, HitsTheNearFaceAtTheRightDistance) {
    const RayCaster caster(unitBoxAt({5, 0, 0}));
    const RayHit hit = caster.cast({0, 0, 0}, {1, 0, 0}, 0.01f, 100.0f);
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(hit.distance, 4.5f, 1e-5f);
    EXPECT_NEAR(std::abs(hit.normal.x()), 1.0f, 1e-5f);
    EXPECT_FALSE(caster.cast({0, 0, 0}, {-1, 0, 0}, 0.01f, 100.0f).hit);
    EXPECT_FALSE(caster.cast({0, 0, 0}, {1, 0, 0}, 0.01f, 4.0f).hit);  // beyond the range limit
}

TEST(RotatingScannerTest, GroundPointsLieOnTheGroundAndTheSweepIsRepeatable) {
    TriangleMesh ground;
    ground.addTriangle({-30, -30, 0}, {30, -30, 0}, {30, 30, 0}, Material::Asphalt, 0);
    ground.addTriangle({-30, -30, 0}, {30, 30, 0}, {-30, 30, 0}, Material::Asphalt, 0);
    const RayCaster caster(ground);
    ScannerSettings settings;
    settings.position = {0, 0, 3.3};
    settings.thetaStepDegrees = 1.0;
    settings.phiStepDegrees = 2.0;
    const Cloud first = scanSweep(caster, ground, settings, 17);
    const Cloud second = scanSweep(caster, ground, settings, 17);
    ASSERT_GT(first.size(), 10000u);
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].x, second[i].x);
        ASSERT_LT(std::abs(first[i].z), 0.06f) << "10 mm range noise, five sigma";
        EXPECT_GE(first[i].intensity, 0.0f);
        EXPECT_LE(first[i].intensity, 40.0f);
    }
}

TEST(TruckSceneTest, TruthCornersSpanTheSpecifiedCompartment) {
    std::mt19937_64 random(8);
    const TruckScene scene = makeTruckScene(SizeClass::Medium, BodyType::Fence, YardSettings{}, random);
    const auto& k = scene.truth.keyPoints;
    EXPECT_NEAR((k[0] - k[3]).norm(), scene.spec.length, 1e-9);
    EXPECT_NEAR((k[0] - k[1]).norm(), scene.spec.width, 1e-9);
    EXPECT_NEAR(k[4].z() - k[0].z(), scene.spec.height, 1e-9);
    EXPECT_EQ(sizeClassOf(scene.spec.length), SizeClass::Medium);
    // The front (K1) is the cab end.
    EXPECT_GT((k[0] - k[3]).dot(scene.truth.forward), 0.0);
}

TEST(TruckSceneTest, TheVehicleCloudIsCutToTheParkingArea) {
    std::mt19937_64 random(9);
    const YardSettings yard;
    const TruckScene scene = makeTruckScene(SizeClass::Small, BodyType::Fence, yard, random);
    ScannerSettings scanner;
    scanner.thetaStepDegrees = 0.5;
    scanner.phiStepDegrees = 0.6;
    const Cloud cloud = scanVehicle(scene, ScanVariant::Standard, yard, scanner, 3);
    ASSERT_GT(cloud.size(), 2000u);
    for (const auto& p : cloud) {
        EXPECT_GE(p.z, yard.cropLowest);
        EXPECT_LE(p.z, yard.cropHighest);
        EXPECT_GE(p.x, 0.0f);
        EXPECT_LE(p.y, yard.parkingWidth);
    }
}

TEST(TruckSceneTest, VariantNamesRoundTripAndUnknownOnesAreRefused) {
    EXPECT_EQ(scanVariantFromString("no-ends"), ScanVariant::NoEnds);
    EXPECT_STREQ(toString(ScanVariant::Box), "box");
    EXPECT_THROW(scanVariantFromString("bus"), std::exception);
}

TEST(TruckSceneTest, TheWidePopulationDrawsWhatRealBaysHave) {
    std::mt19937_64 random(17);
    double tallestFence = 0, highestVan = 0;
    int unequalFences = 0, wideCabs = 0, mostCargo = 0, withoutGate = 0;
    for (int i = 0; i < 300; ++i) {
        const TruckSpec fence = randomTruck(SizeClass::Medium, BodyType::Fence, random, TruckPopulation::Wide);
        tallestFence = std::max(tallestFence, fence.height);
        unequalFences += fence.rightFenceDrop != 0.0;
        wideCabs += fence.cabWidth > 0.0;
        mostCargo = std::max(mostCargo, fence.cargoItems);
        withoutGate += !fence.rearGate;
        const TruckSpec van = randomTruck(SizeClass::Medium, BodyType::Box, random, TruckPopulation::Wide);
        highestVan = std::max(highestVan, van.floorHeight + van.height);
    }
    EXPECT_GT(tallestFence, 1.6);
    EXPECT_GT(highestVan, 3.6) << "vans whose roof is above the 3.3 m scanner";
    EXPECT_GT(unequalFences, 20);
    EXPECT_GT(wideCabs, 60);
    EXPECT_EQ(mostCargo, 8);
    EXPECT_GT(withoutGate, 60);
    // The classic population is unchanged by the wider one's existence.
    std::mt19937_64 a(5), b(5);
    EXPECT_EQ(randomTruck(SizeClass::Small, BodyType::Fence, a).length,
              randomTruck(SizeClass::Small, BodyType::Fence, b, TruckPopulation::Classic).length);
}

TEST(TruckSceneTest, TheWideBayPutsTheScannerBesideEitherLongSide) {
    YardSettings yard;
    yard.population = TruckPopulation::Wide;
    std::mt19937_64 random(3);
    int beyondLeft = 0;
    for (int i = 0; i < 100; ++i) {
        const YardSettings bay = sceneYard(yard, random);
        EXPECT_GE(bay.parkingLength, 15.0);
        EXPECT_LE(bay.parkingWidth, 5.0);
        const ScannerSettings scanner = sceneScanner(bay, ScannerSettings{}, random);
        const double y = scanner.position.y();
        const double distance = y > bay.parkingWidth ? y - bay.parkingWidth : -y;
        EXPECT_GE(distance, 1.0);
        EXPECT_LE(distance, 4.0);
        beyondLeft += y > bay.parkingWidth;
    }
    EXPECT_GT(beyondLeft, 20);
    EXPECT_LT(beyondLeft, 80);
}

}  // namespace
}  // namespace wltcl::core
