#include <gtest/gtest.h>

#include "support/synthetic_clouds.h"
#include "wltcl/core/line_detection/line_detector.h"
#include "wltcl/core/line_detection/region_merging.h"
#include "wltcl/core/keypoints/line_fusion.h"

namespace wltcl::core {
namespace {

TEST(MedianTest, EvenCountsAverageTheMiddlePair) {
    std::vector<double> even{4, 1, 3, 2};
    EXPECT_DOUBLE_EQ(median(even), 2.5);
    std::vector<double> odd{5, 1, 3};
    EXPECT_DOUBLE_EQ(median(odd), 3.0);
    std::vector<double> none;
    EXPECT_DOUBLE_EQ(median(none), 0.0);
}

TEST(RegionsTest, AnOpenBoxSplitsIntoItsFacesAndEveryRegionIsUnique) {
    testing::OpenBox box;
    box.cab = false;
    box.wall = 0.3;  // faces far enough apart to stay separate planes
    const PreparedInput input = prepareInput(testing::sampleOpenBox(box), 10);
    NullProgress progress;
    const PointFeatures features = computePointFeatures(input.points, 33, progress);
    const auto patches = growRegions(input.points, features, {}, progress);
    ASSERT_FALSE(patches.empty());
    std::vector<int> owner(input.points.size(), -1);
    for (std::size_t r = 0; r < patches.size(); ++r) {
        EXPECT_GE(patches[r].size(), 30u);
        for (const auto index : patches[r]) {
            EXPECT_EQ(owner[index], -1) << "point " << index << " is in two regions";
            owner[index] = static_cast<int>(r);
        }
    }
    const auto planes = mergeRegions(input.points, features, patches, {}, progress);
    // floor, two inner and two outer fence faces, the headboard
    EXPECT_GE(planes.size(), 6u);
    EXPECT_LE(planes.size(), 8u);
    std::size_t biggest = 0;
    for (const auto& plane : planes) biggest = std::max(biggest, plane.size());
    const std::size_t floorPoints = static_cast<std::size_t>((6.0 / 0.03 + 1) * (2.3 / 0.03 + 1));
    EXPECT_GT(biggest, floorPoints * 8 / 10);
}

// A closed contour is split where its first raster pixel lies, which can be the middle of a
// side; in-plane fusion (section 10) joins such pieces again.
TEST(LineDetectorTest, FindsBothLongFloorEdgesAfterFusion) {
    testing::OpenBox box;
    box.cab = false;
    const PreparedInput input = prepareInput(testing::sampleOpenBox(box), 10);
    NullProgress progress;
    const LineDetection detection = detectLines(input.points, {}, progress);
    int longFloorLines = 0;
    for (const auto& plane : detection.planes) {
        if (std::abs(plane.normal.z()) < 0.99) continue;
        std::vector<LineSegment> lines;
        for (const auto& contour : plane.contours) lines.insert(lines.end(), contour.begin(), contour.end());
        for (const auto& line : fuseInPlaneLines(lines, plane.cellSize, {}))
            if (line.length() > 5.7 && std::abs(line.midpoint().z() - 1.2) < 0.03) ++longFloorLines;
    }
    EXPECT_EQ(longFloorLines, 2);
    EXPECT_GT(detection.timingMs.count("point_features"), 0u);
}

}  // namespace
}  // namespace wltcl::core
