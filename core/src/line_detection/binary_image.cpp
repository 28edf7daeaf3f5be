#include "wltcl/core/line_detection/binary_image.h"

#include <algorithm>

namespace wltcl::core {
namespace {

// The eight neighbours, counter-clockwise as the image is displayed (rows grow downwards).
constexpr int kStepX[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kStepY[8] = {0, -1, -1, -1, 0, 1, 1, 1};

int directionTo(Pixel from, Pixel to) {
    for (int d = 0; d < 8; ++d)
        if (from.x + kStepX[d] == to.x && from.y + kStepY[d] == to.y) return d;
    return 0;
}

Pixel step(Pixel from, int direction) {
    return {from.x + kStepX[direction], from.y + kStepY[direction]};
}

BinaryImage applySquare(const BinaryImage& image, bool dilate) {
    BinaryImage result(image.columns, image.rows);
    for (int y = 0; y < image.rows; ++y)
        for (int x = 0; x < image.columns; ++x) {
            bool any = false;
            bool all = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx;
                    const int ny = y + dy;
                    const bool set = nx >= 0 && ny >= 0 && nx < image.columns && ny < image.rows &&
                                     image.at(nx, ny) != 0;
                    any = any || set;
                    all = all && set;
                }
            result.at(x, y) = (dilate ? any : all) ? 1 : 0;
        }
    return result;
}

// Follows one border from start (steps 3.1 to 3.5 of Suzuki & Abe), labelling it with
// borderNumber, and returns its pixels.
PixelChain followOneBorder(BinaryImage& image, Pixel start, Pixel background, int borderNumber) {
    PixelChain chain;
    const int first = directionTo(start, background);
    Pixel found{};
    bool any = false;
    for (int k = 0; k < 8 && !any; ++k) {  // clockwise from the background pixel
        const Pixel candidate = step(start, (first - k + 8) % 8);
        if (image.at(candidate.x, candidate.y) != 0) {
            found = candidate;
            any = true;
        }
    }
    if (!any) {  // an isolated pixel
        image.at(start.x, start.y) = -borderNumber;
        chain.push_back(start);
        return chain;
    }
    const Pixel firstFound = found;
    Pixel previous = found;
    Pixel current = start;
    while (true) {
        chain.push_back(current);
        const int from = directionTo(current, previous);
        bool eastExaminedEmpty = false;
        Pixel next = current;
        for (int k = 1; k <= 8; ++k) {  // counter-clockwise, starting after previous
            const int d = (from + k) % 8;
            const Pixel candidate = step(current, d);
            if (image.at(candidate.x, candidate.y) != 0) {
                next = candidate;
                break;
            }
            if (d == 0) eastExaminedEmpty = true;
        }
        if (eastExaminedEmpty)
            image.at(current.x, current.y) = -borderNumber;
        else if (image.at(current.x, current.y) == 1)
            image.at(current.x, current.y) = borderNumber;
        if (next == start && current == firstFound) break;
        previous = current;
        current = next;
    }
    return chain;
}

}  // namespace

BinaryImage closeMorphologically(const BinaryImage& image) {
    return applySquare(applySquare(image, true), false);
}

std::vector<PixelChain> followBorders(const BinaryImage& source) {
    BinaryImage image(source.columns, source.rows);
    for (std::size_t i = 0; i < source.pixels.size(); ++i) image.pixels[i] = source.pixels[i] != 0;
    std::vector<PixelChain> borders;
    int borderNumber = 1;
    for (int y = 1; y + 1 < image.rows; ++y) {
        for (int x = 1; x + 1 < image.columns; ++x) {
            const std::int32_t value = image.at(x, y);
            if (value == 0) continue;
            Pixel background{};
            if (value == 1 && image.at(x - 1, y) == 0) {
                background = {x - 1, y};  // outer border
            } else if (value >= 1 && image.at(x + 1, y) == 0) {
                background = {x + 1, y};  // hole border
            } else {
                continue;
            }
            ++borderNumber;
            borders.push_back(followOneBorder(image, {x, y}, background, borderNumber));
        }
    }
    return borders;
}

}  // namespace wltcl::core
