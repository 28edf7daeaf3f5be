#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/synthetic_clouds.h"
#include "wltcl/core/common/input_error.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {
namespace {

Cloud smallCloud() { return testing::horizontalPatch(1.0, 0.1, 1.0); }

TEST(InputPreparationTest, DropsNonFinitePointsAndDuplicates) {
    Cloud cloud = smallCloud();
    const std::size_t clean = cloud.size();
    Point bad;
    bad.x = std::numeric_limits<float>::quiet_NaN();
    bad.y = bad.z = 0.0f;
    cloud.push_back(bad);
    bad.x = std::numeric_limits<float>::infinity();
    cloud.push_back(bad);
    cloud.push_back(cloud[3]);
    cloud.push_back(cloud[7]);
    const PreparedInput prepared = prepareInput(cloud, 10);
    EXPECT_EQ(prepared.points.size(), clean);
    EXPECT_EQ(prepared.nonFiniteDropped, 2u);
    EXPECT_EQ(prepared.duplicatesDropped, 2u);
    EXPECT_EQ(prepared.pointsIn, clean + 4);
}

TEST(InputPreparationTest, OrderOfTheInputDoesNotMatter) {
    const Cloud cloud = smallCloud();
    const PreparedInput a = prepareInput(cloud, 10);
    const PreparedInput b = prepareInput(testing::shuffled(cloud, 99), 10);
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) EXPECT_EQ(a.points[i], b.points[i]);
}

TEST(InputPreparationTest, TooFewPointsIsAnErrorThatCountsThem) {
    Cloud cloud;
    for (int i = 0; i < 5; ++i) cloud.push_back(smallCloud()[i]);
    cloud.push_back(cloud[0]);
    try {
        prepareInput(cloud, 200);
        FAIL() << "expected an InputError";
    } catch (const InputError& error) {
        EXPECT_STREQ(error.what(),
                     "the cloud has 5 usable points (0 not finite, 1 duplicates); at least 200 are needed");
    }
}

TEST(InputPreparationTest, VoxelThinningKeepsOnePointPerCell) {
    const Cloud dense = testing::horizontalPatch(1.0, 0.005, 1.0);  // 201 x 201 points
    const PreparedInput thinned = prepareInput(dense, 10, 0.05);
    EXPECT_GE(thinned.points.size(), 400u);
    EXPECT_LE(thinned.points.size(), 441u + 42u);
    for (const auto& p : thinned.points) EXPECT_NEAR(p.z(), 1.0f, 1e-6f);
}

}  // namespace
}  // namespace wltcl::core
