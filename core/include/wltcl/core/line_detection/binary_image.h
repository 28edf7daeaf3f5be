#pragma once

#include <cstdint>
#include <vector>

namespace wltcl::core {

// A small row-major image for the plane rasters: 0 is background, anything else foreground.
struct BinaryImage {
    int columns = 0;
    int rows = 0;
    std::vector<std::int32_t> pixels;

    BinaryImage() = default;
    BinaryImage(int columnCount, int rowCount)
        : columns(columnCount), rows(rowCount),
          pixels(static_cast<std::size_t>(columnCount) * rowCount, 0) {}
    std::int32_t& at(int column, int row) {
        return pixels[static_cast<std::size_t>(row) * columns + column];
    }
    std::int32_t at(int column, int row) const {
        return pixels[static_cast<std::size_t>(row) * columns + column];
    }
};

struct Pixel {
    int x = 0;  // column
    int y = 0;  // row
    bool operator==(const Pixel& other) const { return x == other.x && y == other.y; }
};

using PixelChain = std::vector<Pixel>;

// One 3x3 dilation then one 3x3 erosion with a full square; the border counts as background.
BinaryImage closeMorphologically(const BinaryImage& image);

// Every border, outer and hole, as its full 8-connected pixel chain, starting at the first
// border pixel met in raster order: Suzuki & Abe (1985), as OpenCV's findContours with
// RETR_LIST and CHAIN_APPROX_NONE. The image's outermost pixels must be background.
std::vector<PixelChain> followBorders(const BinaryImage& image);

}  // namespace wltcl::core
