#include "wltcl/core/line_detection/contour_segments.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace wltcl::core {
namespace {

struct Splitter {
    const PixelChain& chain;
    int minimumLength;
    double minimumDeviation;
    std::vector<std::pair<int, int>> strings;  // [first, last) pixel ranges

    double deviation(int index, int first, int last) const {
        const double ax = chain[first].x, ay = chain[first].y;
        const double dx = chain[last].x - ax, dy = chain[last].y - ay;
        const double length = std::hypot(dx, dy);
        const double px = chain[index].x - ax, py = chain[index].y - ay;
        if (length == 0.0) return std::hypot(px, py);
        return std::abs(px * dy - py * dx) / length;
    }

    void split(int first, int last) {
        int farthest = first;
        double largest = -1.0;
        for (int m = first; m < last; ++m) {
            const double d = deviation(m, first, last);
            if (d > largest) {
                largest = d;
                farthest = m;
            }
        }
        const int half = minimumLength / 2;
        if (largest >= minimumDeviation) {
            if (farthest - first + 1 >= half && last - farthest + 1 >= half && farthest > first) {
                split(first, farthest);
                split(farthest, last);
            }
            return;
        }
        if (last - first > minimumLength) strings.emplace_back(first, last);
    }
};

// Total least squares through the pixels [first, last); endpoints from the first and last
// pixel along the line's dominant axis.
bool fitString(const PixelChain& chain, int first, int last, Segment2& segment) {
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (int i = first; i < last; ++i) mean += Eigen::Vector2d(chain[i].x, chain[i].y);
    mean /= (last - first);
    Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
    for (int i = first; i < last; ++i) {
        const Eigen::Vector2d d = Eigen::Vector2d(chain[i].x, chain[i].y) - mean;
        covariance += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
    const Eigen::Vector2d normal = solver.eigenvectors().col(0);
    const Pixel a = chain[first];
    const Pixel b = chain[last - 1];
    if (std::abs(normal.x()) < std::abs(normal.y())) {  // "horizontal": y = kx + c
        const double k = -normal.x() / normal.y();
        const double c = mean.y() - k * mean.x();
        segment.start = {a.x, k * a.x + c};
        segment.end = {b.x, k * b.x + c};
    } else {  // x = ky + c
        const double k = -normal.y() / normal.x();
        const double c = mean.x() - k * mean.y();
        segment.start = {k * a.y + c, a.y};
        segment.end = {k * b.y + c, b.y};
    }
    return (segment.end - segment.start).squaredNorm() > 0.0;
}

}  // namespace

std::vector<Segment2> segmentsFromContour(const PixelChain& chain, int minimumLength,
                                          double minimumDeviation) {
    std::vector<Segment2> segments;
    if (static_cast<int>(chain.size()) < 2) return segments;
    Splitter splitter{chain, minimumLength, minimumDeviation, {}};
    splitter.split(0, static_cast<int>(chain.size()) - 1);
    for (const auto& [first, last] : splitter.strings) {
        if (last - first < minimumLength) continue;
        Segment2 segment;
        if (!fitString(chain, first, last, segment)) continue;
        const Eigen::Vector2d delta = segment.end - segment.start;
        if (std::abs(delta.x()) + std::abs(delta.y()) < minimumLength) continue;
        segments.push_back(segment);
    }
    return segments;
}

}  // namespace wltcl::core
