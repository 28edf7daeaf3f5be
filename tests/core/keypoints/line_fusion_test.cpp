#include <gtest/gtest.h>

#include "wltcl/core/keypoints/line_fusion.h"

namespace wltcl::core {
namespace {

LineSegment segment(double x0, double y0, double z0, double x1, double y1, double z1) {
    return {Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1)};
}

TEST(LineFusionTest, CollinearPiecesAcrossAGapBecomeOneLine) {
    // A fence top broken by cargo: 0-3 m and 4.5-9 m.
    const auto fused = fuseInPlaneLines({segment(0, 1, 2, 3, 1, 2), segment(4.5, 1.005, 2, 9, 1.005, 2)},
                                        0.02, LineFusionSettings{});
    ASSERT_EQ(fused.size(), 1u);
    EXPECT_NEAR(fused[0].length(), 9.0, 1e-6);
    // Projected onto the longer piece's line.
    EXPECT_NEAR(fused[0].start.y(), 1.005, 1e-9);
}

TEST(LineFusionTest, ParallelLinesApartAreKept) {
    const auto fused = fuseInPlaneLines({segment(0, 1, 2, 6, 1, 2), segment(0, 1.3, 2, 6, 1.3, 2)}, 0.02,
                                        LineFusionSettings{});
    EXPECT_EQ(fused.size(), 2u);
}

TEST(LineFusionTest, ContainedPieceIsAbsorbed) {
    const auto fused = fuseInPlaneLines({segment(0, 0, 1, 8, 0, 1), segment(2, 0.01, 1, 3, 0.01, 1)}, 0.02,
                                        LineFusionSettings{});
    ASSERT_EQ(fused.size(), 1u);
    EXPECT_NEAR(fused[0].length(), 8.0, 1e-9);
}

TEST(LineFusionTest, LatitudeBinOfAVerticalLineStaysInRange) {
    EXPECT_EQ(latitudeBin(Eigen::Vector3d::UnitZ()), 14);
    EXPECT_EQ(latitudeBin(Eigen::Vector3d::UnitX()), 0);
    EXPECT_EQ(latitudeBin(Eigen::Vector3d(1, 0, 0.2).normalized()), 1);
}

}  // namespace
}  // namespace wltcl::core
