// Colouring by plane segment: each point gets the plane whose rectangle holds it.
#include <gtest/gtest.h>

#include "support/synthetic_clouds.h"
#include "wltcl/core/keypoints/plane_labels.h"

namespace wltcl::core {
namespace {

// A rectangle along x with the given centre, normal and size.
DetectedPlane rectangle(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double length, double width) {
    DetectedPlane plane;
    plane.centroid = plane.extentCentre = centre;
    plane.normal = normal;
    plane.principalAxis = Eigen::Vector3d::UnitX();
    plane.length = length;
    plane.width = width;
    return plane;
}

DetectedPlane floorPlane() { return rectangle({2.0, 1.0, 1.0}, Eigen::Vector3d::UnitZ(), 4.0, 2.0); }
DetectedPlane wallPlane() { return rectangle({2.0, 0.0, 1.5}, Eigen::Vector3d::UnitY(), 4.0, 1.0); }

Point at(float x, float y, float z) { return testing::pointAt(x, y, z); }

TEST(PlaneLabelsTest, PointsGetTheirPlaneAndOthersNone) {
    Cloud cloud;
    cloud.push_back(at(1.0f, 1.0f, 1.01f));   // on the floor
    cloud.push_back(at(3.0f, 0.01f, 1.8f));   // on the wall
    cloud.push_back(at(1.0f, 1.0f, 1.5f));    // above the floor, off both
    cloud.push_back(at(6.0f, 1.0f, 1.0f));    // in the floor's plane but beyond its end
    const auto labels = planeLabels(cloud, {floorPlane(), wallPlane()});
    EXPECT_EQ(labels, (std::vector<int>{0, 1, -1, -1}));
}

TEST(PlaneLabelsTest, WhereTwoPlanesMeetTheNearerWins) {
    Cloud cloud;
    cloud.push_back(at(2.0f, 0.02f, 1.03f));  // 3 cm above the floor, 2 cm off the wall
    EXPECT_EQ(planeLabels(cloud, {floorPlane(), wallPlane()}).front(), 1);
}

}  // namespace
}  // namespace wltcl::core
