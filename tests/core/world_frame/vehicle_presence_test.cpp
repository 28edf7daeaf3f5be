#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "support/synthetic_clouds.h"
#include "wltcl/core/simulation/truck_scene.h"
#include "wltcl/core/world_frame/vehicle_presence.h"

namespace wltcl::core {
namespace {

// Points on the top and the four sides of an upright box standing on the ground, 2 cm apart.
void addBox(Cloud& cloud, double x, double y, double length, double width, double height) {
    const double step = 0.02;
    const auto add = [&](double px, double py, double pz) { cloud.push_back(testing::pointAt(px, py, pz, 100.0f)); };
    for (double a = 0; a <= length; a += step)
        for (double b = 0; b <= width; b += step) add(x + a, y + b, height);
    for (double a = 0; a <= length; a += step)
        for (double z = 0.3; z <= height; z += step) {
            add(x + a, y, z);
            add(x + a, y + width, z);
        }
    for (double b = 0; b <= width; b += step)
        for (double z = 0.3; z <= height; z += step) {
            add(x, y + b, z);
            add(x + length, y + b, z);
        }
}

TEST(VehiclePresenceTest, ScannedTrucksOfEverySizeAndBodyArePresent) {
    for (const SizeClass size : {SizeClass::Small, SizeClass::Medium, SizeClass::Large}) {
        for (const BodyType body : {BodyType::Fence, BodyType::Box}) {
            std::mt19937_64 random(31);
            YardSettings yard;
            const TruckScene scene = makeTruckScene(size, body, yard, random);
            const Cloud vehicle = scanVehicle(scene, ScanVariant::Standard, yard, ScannerSettings{}, 31);
            const VehiclePresence presence = checkVehiclePresence(vehicle);
            EXPECT_TRUE(presence.present) << presence.reason;
            EXPECT_GT(presence.largest.length, 4.0);
            EXPECT_GT(presence.largest.height, 1.5);
        }
    }
}

TEST(VehiclePresenceTest, APersonAndAPalletInAnEmptyBayAreNoVehicle) {
    Cloud bay;
    addBox(bay, 3.0, 1.0, 0.45, 0.35, 1.75);  // a person
    addBox(bay, 9.0, 2.0, 1.2, 1.0, 1.1);     // a loaded pallet
    ASSERT_GT(bay.size(), 500u);
    const VehiclePresence presence = checkVehiclePresence(bay);
    EXPECT_FALSE(presence.present);
    EXPECT_NEAR(presence.largest.height, 1.1, 0.03) << "the pallet has more points than the person";
    EXPECT_LT(presence.largest.length, 1.7);
    EXPECT_NE(presence.reason.find("largest object in the parking area is 1.2 m x 1.0 m and 1.1 m high"), std::string::npos)
        << presence.reason;
}

TEST(VehiclePresenceTest, ObjectsApartAreMeasuredOneByOne) {
    // Together they span 5.5 m, as long as a small truck; each alone is 1.5 m.
    Cloud bay;
    addBox(bay, 1.0, 1.0, 1.5, 1.0, 1.5);
    addBox(bay, 5.0, 1.0, 1.5, 1.0, 1.5);
    EXPECT_FALSE(checkVehiclePresence(bay).present);
}

TEST(VehiclePresenceTest, ALongLowObjectIsNoVehicle) {
    Cloud bay;
    addBox(bay, 1.0, 1.0, 5.0, 0.3, 0.6);  // a row of kerb stones, a trailer bed without sides
    const VehiclePresence presence = checkVehiclePresence(bay);
    EXPECT_FALSE(presence.present);
    EXPECT_GT(presence.largest.length, 4.9);
}

TEST(VehiclePresenceTest, AStrayPointFarAwayOnlyCoarsensTheGrid) {
    Cloud bay;
    addBox(bay, 1.0, 1.0, 6.0, 2.4, 3.0);  // a box body
    bay.push_back(testing::pointAt(2000.0, -1500.0, 1.0));
    const VehiclePresence presence = checkVehiclePresence(bay);
    EXPECT_TRUE(presence.present) << presence.reason;
    EXPECT_NEAR(presence.largest.length, 6.0, 0.05);
}

TEST(VehiclePresenceTest, AnEmptyOrNonFiniteCloudIsNoVehicle) {
    EXPECT_EQ(checkVehiclePresence(Cloud{}).reason, "no points in the parking area");
    Cloud broken;
    pcl::PointXYZI nan;
    nan.x = nan.y = nan.z = std::numeric_limits<float>::quiet_NaN();
    broken.push_back(nan);
    EXPECT_FALSE(checkVehiclePresence(broken).present);
}

}  // namespace
}  // namespace wltcl::core
