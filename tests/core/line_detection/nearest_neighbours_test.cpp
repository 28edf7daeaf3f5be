#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "support/synthetic_clouds.h"
#include "wltcl/core/line_detection/nearest_neighbours.h"

namespace wltcl::core {
namespace {

// Squared distance summed in the search's order, so rounding cannot reorder near-ties.
float squaredDistance(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    const float dx = a.x() - b.x(), dy = a.y() - b.y(), dz = a.z() - b.z();
    return dx * dx + dy * dy + dz * dz;
}

// The k nearest by brute force: sorted by squared distance, ties to the lower index.
std::vector<std::uint32_t> bruteForce(const PointList& points, std::size_t point, int k) {
    std::vector<std::pair<float, std::uint32_t>> all(points.size());
    for (std::uint32_t i = 0; i < points.size(); ++i) all[i] = {squaredDistance(points[i], points[point]), i};
    const auto count = std::min<std::size_t>(all.size(), static_cast<std::size_t>(k));
    std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(count), all.end());
    std::vector<std::uint32_t> nearest(count);
    for (std::size_t j = 0; j < count; ++j) nearest[j] = all[j].second;
    return nearest;
}

// Searches the whole cloud in ranges of `range` points and checks the rows against brute force
// (about 3000 of them, spread over the cloud, so large clouds stay quick).
void expectExact(const PointList& points, int k, std::size_t range) {
    const NearestNeighbourSearch search(points, k);
    const std::size_t stride = std::max<std::size_t>(1, points.size() / 3000);
    std::size_t visited = 0, mismatches = 0;
    for (std::size_t begin = 0; begin < points.size(); begin += range) {
        search.searchRange(begin, std::min(points.size(), begin + range), [&](const NeighbourRow& row) {
            EXPECT_EQ(row.point, visited);
            ++visited;
            if (row.point % stride != 0) return;
            const std::vector<std::uint32_t> expected = bruteForce(points, row.point, k);
            ASSERT_EQ(row.found, static_cast<int>(expected.size()));
            if (!std::equal(expected.begin(), expected.end(), row.indices)) ++mismatches;
            for (int j = 0; j < row.found; ++j)
                EXPECT_EQ(row.squaredDistances[j], squaredDistance(points[row.indices[j]], points[row.point]));
        });
    }
    EXPECT_EQ(visited, points.size());
    EXPECT_EQ(mismatches, 0u);
}

PointList inZOrder(const Cloud& cloud) { return prepareInput(cloud, 1).points; }

TEST(NearestNeighbourSearchTest, TruckLikeSurfacesMatchBruteForce) {
    testing::OpenBox box;
    expectExact(inZOrder(testing::sampleOpenBox(box)), 33, 2048);
}

TEST(NearestNeighbourSearchTest, AGridFullOfEqualDistancesBreaksTiesByIndex) {
    expectExact(inZOrder(testing::horizontalPatch(0.8, 0.02, 0.0)), 33, 500);
}

TEST(NearestNeighbourSearchTest, UnsortedPointsWithDensityJumpsMatchBruteForce) {
    // Clusters of very different density, far apart, in random order: neighbourhoods change
    // size from one point to the next, which the group search must notice.
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    PointList points;
    const float spreads[] = {0.01f, 0.3f, 2.0f};
    for (int cluster = 0; cluster < 3; ++cluster) {
        for (int i = 0; i < 700; ++i) {
            points.emplace_back(10.0f * cluster + spreads[cluster] * unit(random),
                                spreads[cluster] * unit(random), 0.05f * spreads[cluster] * unit(random));
        }
    }
    std::shuffle(points.begin(), points.end(), random);
    expectExact(points, 33, 1000);
}

TEST(NearestNeighbourSearchTest, IsolatedPointsFarFromADensePatchMatchBruteForce) {
    // Dust and far returns: single points metres away from everything, in Z-order with the rest.
    Cloud cloud = testing::horizontalPatch(0.6, 0.01, 0.0);
    std::mt19937 random(11);
    std::uniform_real_distribution<float> far(-40.0f, 40.0f);
    for (int i = 0; i < 300; ++i) {
        const double x = far(random), y = far(random), z = 0.1 * far(random);
        cloud.push_back(testing::pointAt(x, y, z));
    }
    expectExact(inZOrder(cloud), 33, 2048);
}

TEST(NearestNeighbourSearchTest, FewerPointsThanKGivesEveryPoint) {
    PointList points{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}};
    expectExact(points, 33, 3);
}

}  // namespace
}  // namespace wltcl::core
