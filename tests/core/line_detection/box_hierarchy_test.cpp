#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "support/synthetic_clouds.h"
#include "wltcl/core/line_detection/box_hierarchy.h"

namespace wltcl::core {
namespace {

std::vector<std::uint32_t> withinByBruteForce(const PointList& points, const Eigen::Vector3f& centre, float radius) {
    std::vector<std::uint32_t> inside;
    for (std::uint32_t i = 0; i < points.size(); ++i)
        if ((points[i] - centre).squaredNorm() <= radius * radius) inside.push_back(i);
    return inside;
}

void expectSameAsBruteForce(const PointList& points, const std::vector<float>& radii) {
    const BoxHierarchy boxes(points);
    std::mt19937 random(3);
    std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
    for (int query = 0; query < 200; ++query) {
        const Eigen::Vector3f centre = points[pick(random)] + Eigen::Vector3f(0.01f, -0.02f, 0.005f);
        for (const float radius : radii) {
            PointArray<std::uint32_t> found;
            boxes.collectWithin(centre, radius, found);
            std::vector<std::uint32_t> sorted(found.begin(), found.end());
            std::sort(sorted.begin(), sorted.end());
            EXPECT_EQ(sorted, withinByBruteForce(points, centre, radius)) << "radius " << radius;
        }
    }
}

TEST(BoxHierarchyTest, RadiusQueriesOnZOrderedSurfacesMatchBruteForce) {
    testing::OpenBox box;
    expectSameAsBruteForce(prepareInput(testing::sampleOpenBox(box), 1).points, {0.0f, 0.05f, 0.3f, 2.0f, 50.0f});
}

TEST(BoxHierarchyTest, PointsInAnyOrderGiveTheSameAnswers) {
    PointList points = prepareInput(testing::horizontalPatch(1.0, 0.02, 0.3), 1).points;
    std::shuffle(points.begin(), points.end(), std::mt19937(5));
    expectSameAsBruteForce(points, {0.03f, 0.2f, 1.0f});
}

TEST(BoxHierarchyTest, AnEmptyCloudFindsNothing) {
    const PointList none;
    const BoxHierarchy boxes(none);
    PointArray<std::uint32_t> found;
    boxes.collectWithin(Eigen::Vector3f::Zero(), 10.0f, found);
    EXPECT_TRUE(found.empty());
}

}  // namespace
}  // namespace wltcl::core
