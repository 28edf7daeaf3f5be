#include <gtest/gtest.h>

#include <cmath>

#include "support/synthetic_clouds.h"
#include "wltcl/core/line_detection/point_features.h"

namespace wltcl::core {
namespace {

TEST(PointFeaturesTest, PlaneGivesVerticalNormalsZeroCurvatureAndGridScale) {
    const PreparedInput input = prepareInput(testing::horizontalPatch(1.0, 0.02, 0.5), 10);
    NullProgress progress;
    const PointFeatures features = computePointFeatures(input.points, 33, progress);
    ASSERT_EQ(features.normals.size(), input.points.size());
    for (std::size_t i = 0; i < input.points.size(); ++i) {
        EXPECT_NEAR(std::abs(features.normals[i].z()), 1.0f, 1e-4f);
        EXPECT_NEAR(features.curvature[i], 0.0f, 1e-6f);
        // 3rd true neighbour on a square grid: one spacing (4 at that distance) or sqrt 2.
        EXPECT_GE(features.scale[i], 0.0199f);
        EXPECT_LE(features.scale[i], 0.0284f);
    }
    EXPECT_NEAR(features.globalScale, 0.02, 0.002);
}

TEST(PointFeaturesTest, NeighbourListsStartWithThePointAndAreSortedByDistance) {
    const PreparedInput input = prepareInput(testing::horizontalPatch(0.6, 0.03, 0.0), 10);
    NullProgress progress;
    const PointFeatures features = computePointFeatures(input.points, 20, progress);
    for (std::size_t i = 0; i < input.points.size(); ++i) {
        const std::uint32_t* row = features.neighboursOf(i);
        EXPECT_EQ(row[0], i);
        EXPECT_EQ(features.found[i], 20);
        for (int j = 1; j < 20; ++j)
            EXPECT_LE((input.points[row[j - 1]] - input.points[i]).squaredNorm(),
                      (input.points[row[j]] - input.points[i]).squaredNorm() + 1e-9f);
    }
}

TEST(PointFeaturesTest, CornerPointsAreMoreCurvedThanFacePoints) {
    testing::OpenBox box;
    box.cab = false;
    const PreparedInput input = prepareInput(testing::sampleOpenBox(box), 10);
    NullProgress progress;
    const PointFeatures features = computePointFeatures(input.points, 33, progress);
    float onFace = 0.0f, atEdge = 0.0f;
    for (std::size_t i = 0; i < input.points.size(); ++i) {
        const auto& p = input.points[i];
        if (std::abs(p.z() - 1.2f) < 0.01f && std::abs(p.y() - 1.15f) < 0.02f && std::abs(p.x() - 3.0f) < 0.05f)
            onFace = std::max(onFace, features.curvature[i]);
        if (std::abs(p.z() - 1.2f) < 0.01f && std::abs(p.y()) < 0.01f && std::abs(p.x() - 3.0f) < 0.05f)
            atEdge = std::max(atEdge, features.curvature[i]);
    }
    EXPECT_LT(onFace, 1e-4f);
    EXPECT_GT(atEdge, 0.02f);
}

}  // namespace
}  // namespace wltcl::core
