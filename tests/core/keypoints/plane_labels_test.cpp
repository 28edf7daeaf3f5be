// Colouring by plane segment: each point gets the plane whose rectangle holds it.
#include <gtest/gtest.h>

#include "wltcl/core/keypoints/plane_labels.h"

namespace wltcl::core {
namespace {

DetectedPlane floorPlane() {
    DetectedPlane plane;
    plane.centroid = plane.extentCentre = Eigen::Vector3d(2.0, 1.0, 1.0);
    plane.normal = Eigen::Vector3d::UnitZ();
    plane.principalAxis = Eigen::Vector3d::UnitX();
    plane.length = 4.0;
    plane.width = 2.0;
    return plane;
}

DetectedPlane wallPlane() {
    DetectedPlane plane;
    plane.centroid = plane.extentCentre = Eigen::Vector3d(2.0, 0.0, 1.5);
    plane.normal = Eigen::Vector3d::UnitY();
    plane.principalAxis = Eigen::Vector3d::UnitX();
    plane.length = 4.0;
    plane.width = 1.0;
    return plane;
}

Point at(float x, float y, float z) {
    Point p;
    p.x = x, p.y = y, p.z = z;
    return p;
}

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
