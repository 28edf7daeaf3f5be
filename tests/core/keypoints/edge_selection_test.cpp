#include <gtest/gtest.h>

#include "wltcl/core/keypoints/contour_completion.h"
#include "wltcl/core/keypoints/edge_selection.h"
#include "wltcl/core/keypoints/keypoint_labelling.h"
#include "wltcl/core/keypoints/loadable_region.h"

namespace wltcl::core {
namespace {

LineSegment along(double y, double z, double x0, double x1) {
    return {Eigen::Vector3d(x0, y, z), Eigen::Vector3d(x1, y, z)};
}

// The four longitudinal edges of a 6 x 2.3 x 0.8 compartment (floor at 1.2), plus clutter.
std::vector<LineSegment> compartmentLines() {
    return {along(0.0, 2.0, 0, 6.0),   along(2.3, 2.0, 0.2, 5.9), along(0.0, 1.2, 0.5, 5.5),
            along(2.3, 1.2, 1.0, 4.0), along(0.01, 1.99, 1, 2),     // duplicate of the first
            {Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 2.3, 2)},  // a transverse line
            along(1.0, 1.5, 2.0, 3.0)};
}

TEST(EdgeSelectionTest, PicksTheFourEdgesInCyclicOrder) {
    const EdgeSelection selection = selectLongitudinalEdges(compartmentLines(), {});
    ASSERT_TRUE(selection.edges) << selection.failure;
    const auto& e = *selection.edges;
    EXPECT_NEAR(e[0].length(), 6.0, 1e-9);  // l1 is the longest
    // l1 -> l2 -> l3 -> l4 walks round the cross-section: l2 is the nearest to l1, l3 is
    // diagonal to l1.
    EXPECT_NEAR(distanceToLine(e[1].midpoint(), e[0]), std::min(0.8, 2.3), 1e-9);
    EXPECT_NEAR(distanceToLine(e[2].midpoint(), e[0]), std::hypot(2.3, 0.8), 1e-9);
    for (const auto& line : e) EXPECT_GT(line.direction().dot(e[0].direction()), 0.99);
}

TEST(EdgeSelectionTest, TooFewEdgesIsAFailureInWords) {
    const EdgeSelection selection = selectLongitudinalEdges({along(0, 2, 0, 6), along(2.3, 2, 0, 6)}, {});
    EXPECT_FALSE(selection.edges);
    EXPECT_EQ(selection.failure, "fewer than 4 longitudinal edges found (2 of 4)");
}

TEST(ContourCompletionTest, LinesExtendToTheirNeighboursButNeverShrink) {
    const EdgeSelection selection = selectLongitudinalEdges(compartmentLines(), {});
    ASSERT_TRUE(selection.edges);
    const EdgeQuad completed = completeContour(*selection.edges, false);
    for (std::size_t j = 0; j < 4; ++j) EXPECT_GE(completed[j].length(), (*selection.edges)[j].length() - 1e-9);
    EXPECT_NEAR(completed[1].length(), 6.0, 1e-9);
    const EdgeQuad snapped = completeContour(*selection.edges, true);
    for (const auto& line : snapped) {
        EXPECT_NEAR(line.start.x(), 0.0, 1e-9);
        EXPECT_NEAR(line.end.x(), 6.0, 1e-9);
    }
}

TEST(KeyPointLabellingTest, LabelsFollowTheVehicleFrame) {
    const EdgeQuad edges = completeContour(*selectLongitudinalEdges(compartmentLines(), {}).edges, true);
    const VehicleAxes axes = vehicleAxesFrom(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX());
    const LabelledKeyPoints labelled = labelKeyPoints(edges, axes);
    ASSERT_TRUE(labelled.points) << labelled.failure;
    const KeyPoints& k = *labelled.points;
    EXPECT_TRUE(k[0].isApprox(Eigen::Vector3d(6, 2.3, 1.2)));  // front-left-bottom
    EXPECT_TRUE(k[1].isApprox(Eigen::Vector3d(6, 0, 1.2)));
    EXPECT_TRUE(k[2].isApprox(Eigen::Vector3d(0, 0, 1.2)));
    EXPECT_TRUE(k[7].isApprox(Eigen::Vector3d(0, 2.3, 2.0)));  // rear-left-top
    EXPECT_STREQ(kKeyPointLabels[0], "front-left-bottom");

    const VehicleAxes reversed = vehicleAxesFrom(Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitX());
    const KeyPoints r = *labelKeyPoints(edges, reversed).points;
    EXPECT_TRUE(r[0].isApprox(Eigen::Vector3d(0, 0, 1.2)));  // front is now at x = 0, left at y = 0
}

TEST(KeyPointLabellingTest, FourLinesOnOneLevelAreADegenerateCrossSection) {
    const EdgeQuad flat{along(0, 1, 0, 6), along(0.5, 1, 0, 6), along(1.5, 1, 0, 6), along(2.3, 1, 0, 6)};
    const auto labelled = labelKeyPoints(flat, vehicleAxesFrom(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX()));
    EXPECT_FALSE(labelled.points);
    EXPECT_EQ(labelled.failure, "degenerate cross-section");
}

TEST(LoadableRegionTest, BoxMeasuresTheKeyPoints) {
    const EdgeQuad edges = completeContour(*selectLongitudinalEdges(compartmentLines(), {}).edges, true);
    const VehicleAxes axes = vehicleAxesFrom(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitX());
    const KeyPoints k = *labelKeyPoints(edges, axes).points;
    const LoadableRegion box = loadableRegionOf(k, axes, {});
    EXPECT_NEAR(box.length, 6.0, 1e-9);
    EXPECT_NEAR(box.width, 2.3, 1e-9);
    EXPECT_NEAR(box.height, 0.8, 1e-9);
    EXPECT_NEAR(box.volume, 6.0 * 2.3 * 0.8, 1e-9);
    EXPECT_NEAR(box.yawDegrees, 0.0, 1e-9);
    EXPECT_TRUE(box.centre.isApprox(Eigen::Vector3d(3, 1.15, 1.6)));
    EXPECT_NEAR(boxResidual(k, box, axes), 0.0, 1e-9);
    const LoadableRegion limited = loadableRegionOf(k, axes, {0.1, 0.5});
    EXPECT_NEAR(limited.length, 5.8, 1e-9);
    EXPECT_NEAR(limited.height, 0.5, 1e-9);
}

}  // namespace
}  // namespace wltcl::core
