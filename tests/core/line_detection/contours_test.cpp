#include <gtest/gtest.h>

#include <cmath>

#include "wltcl/core/line_detection/binary_image.h"
#include "wltcl/core/line_detection/contour_segments.h"

namespace wltcl::core {
namespace {

BinaryImage filledRectangle(int columns, int rows, int x0, int y0, int x1, int y1) {
    BinaryImage image(columns, rows);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) image.at(x, y) = 1;
    return image;
}

TEST(BorderFollowingTest, ARectangleHasOneBorderThroughEveryEdgePixel) {
    const BinaryImage image = filledRectangle(30, 20, 4, 4, 23, 13);  // 20 x 10 pixels
    const auto borders = followBorders(image);
    ASSERT_EQ(borders.size(), 1u);
    EXPECT_EQ(borders[0].size(), 2u * 20 + 2u * 10 - 4);
    EXPECT_EQ(borders[0].front(), (Pixel{4, 4}));  // first border pixel in raster order
    for (const auto& pixel : borders[0])
        EXPECT_TRUE(pixel.x == 4 || pixel.x == 23 || pixel.y == 4 || pixel.y == 13);
}

TEST(BorderFollowingTest, AHoleGivesASecondBorder) {
    BinaryImage image = filledRectangle(40, 30, 4, 4, 33, 23);
    for (int y = 10; y <= 16; ++y)
        for (int x = 12; x <= 20; ++x) image.at(x, y) = 0;
    const auto borders = followBorders(image);
    EXPECT_EQ(borders.size(), 2u);
}

TEST(BorderFollowingTest, AnIsolatedPixelIsItsOwnBorder) {
    BinaryImage image(10, 10);
    image.at(5, 5) = 1;
    const auto borders = followBorders(image);
    ASSERT_EQ(borders.size(), 1u);
    EXPECT_EQ(borders[0].size(), 1u);
}

TEST(MorphologicalClosingTest, FillsOnePixelGapsAndKeepsTheOutline) {
    BinaryImage image = filledRectangle(30, 20, 4, 4, 23, 13);
    image.at(10, 8) = 0;
    image.at(15, 9) = 0;
    const BinaryImage closed = closeMorphologically(image);
    EXPECT_EQ(closed.at(10, 8), 1);
    EXPECT_EQ(closed.at(15, 9), 1);
    EXPECT_EQ(closed.at(4, 4), 1);
    EXPECT_EQ(closed.at(3, 4), 0);
}

TEST(ContourSegmentsTest, ARectangleOutlineGivesItsFourSides) {
    const auto borders = followBorders(filledRectangle(80, 50, 4, 4, 63, 33));  // 60 x 30
    ASSERT_EQ(borders.size(), 1u);
    const auto segments = segmentsFromContour(borders[0], 10);
    ASSERT_EQ(segments.size(), 4u);
    int horizontal = 0, vertical = 0;
    for (const auto& s : segments) {
        const Eigen::Vector2d d = s.end - s.start;
        if (std::abs(d.y()) < 1.0 && std::abs(d.x()) > 50) ++horizontal;
        if (std::abs(d.x()) < 1.0 && std::abs(d.y()) > 20) ++vertical;
    }
    EXPECT_EQ(horizontal, 2);
    EXPECT_EQ(vertical, 2);
}

TEST(ContourSegmentsTest, ACircleIsNotMadeOfLongStraightSegments) {
    BinaryImage image(80, 80);
    for (int y = 0; y < 80; ++y)
        for (int x = 0; x < 80; ++x)
            if (std::hypot(x - 40, y - 40) < 30) image.at(x, y) = 1;
    const auto borders = followBorders(image);
    ASSERT_EQ(borders.size(), 1u);
    for (const auto& s : segmentsFromContour(borders[0], 10)) EXPECT_LT((s.end - s.start).norm(), 40.0);
}

}  // namespace
}  // namespace wltcl::core
