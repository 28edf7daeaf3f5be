#include "wltcl/core/line_detection/plane_lines.h"

#include <algorithm>
#include <cmath>

#include "wltcl/core/line_detection/contour_segments.h"
#include "wltcl/core/line_detection/point_set_pca.h"

namespace wltcl::core {
namespace {

constexpr int kMargin = 4;

void fitPlaneFrame(const PointList& points, const Region& plane, PlaneLines& result) {
    const PointSetPca pca = analysePointSet(points, plane);
    result.centroid = pca.mean;
    result.normal = pca.normal();
    result.axisX = pca.principalAxis();
    result.axisY = result.axisX.cross(result.normal).normalized();
}

double cellSizeOf(const PointFeatures& features, const Region& plane) {
    std::vector<float> scales(plane.size());
    for (std::size_t i = 0; i < plane.size(); ++i) scales[i] = features.scale[plane[i]];
    const std::size_t rank = std::min(plane.size() * 9 / 10, plane.size() - 1);
    std::nth_element(scales.begin(), scales.begin() + static_cast<std::ptrdiff_t>(rank), scales.end());
    return 0.75 * scales[rank];
}

// The plane's footprint as a rectangle in its PCA frame, from robust quantiles: a few stray
// points (noise, a neighbouring surface) must not stretch it.
void describeExtent(const std::vector<Eigen::Vector2d>& planar, PlaneLines& result) {
    std::vector<double> xs(planar.size()), ys(planar.size());
    for (std::size_t i = 0; i < planar.size(); ++i) {
        xs[i] = planar[i].x();
        ys[i] = planar[i].y();
    }
    auto quantile = [](std::vector<double>& values, double q) {
        const auto rank = static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
        std::nth_element(values.begin(), values.begin() + rank, values.end());
        return values[static_cast<std::size_t>(rank)];
    };
    const double x0 = quantile(xs, 0.002), x1 = quantile(xs, 0.998);
    const double y0 = quantile(ys, 0.002), y1 = quantile(ys, 0.998);
    result.extentX = x1 - x0;
    result.extentY = y1 - y0;
    result.extentCentre = result.centroid + 0.5 * (x0 + x1) * result.axisX + 0.5 * (y0 + y1) * result.axisY;
}

}  // namespace

bool extractPlaneLines(const PointList& points, const PointFeatures& features,
                       const Region& plane, PlaneLines& result) {
    result = PlaneLines{};
    result.pointCount = plane.size();
    fitPlaneFrame(points, plane, result);

    std::vector<Eigen::Vector2d> planar(plane.size());
    Eigen::Vector2d lowest = Eigen::Vector2d::Constant(1e300);
    Eigen::Vector2d highest = Eigen::Vector2d::Constant(-1e300);
    for (std::size_t i = 0; i < plane.size(); ++i) {
        const Eigen::Vector3d v = points[plane[i]].cast<double>() - result.centroid;
        planar[i] = {v.dot(result.axisX), v.dot(result.axisY)};
        lowest = lowest.cwiseMin(planar[i]);
        highest = highest.cwiseMax(planar[i]);
    }
    double cell = cellSizeOf(features, plane);
    const Eigen::Vector2d extent = highest - lowest;
    describeExtent(planar, result);
    if (extent.x() * extent.y() / (cell * cell) > kMaxPlanePixels)
        cell = std::sqrt(extent.x() * extent.y() / kMaxPlanePixels);
    result.cellSize = cell;

    const int columns = static_cast<int>(std::floor(extent.x() / cell + 2 * kMargin));
    const int rows = static_cast<int>(std::floor(extent.y() / cell + 2 * kMargin));
    if (columns < 10 || rows < 10) return false;
    BinaryImage raster(columns, rows);
    for (const auto& p : planar) {
        const int u = static_cast<int>(std::floor((p.x() - lowest.x()) / cell + 0.5 + kMargin));
        const int v = static_cast<int>(std::floor((p.y() - lowest.y()) / cell + 0.5 + kMargin));
        raster.at(std::clamp(u, 0, columns - 1), std::clamp(v, 0, rows - 1)) = 1;
    }

    const int minimumLength =
        static_cast<int>(std::floor(std::max(8.0 * features.globalScale / cell, 10.0)));
    auto toSpace = [&](const Eigen::Vector2d& pixel) {
        const double x = (pixel.x() - kMargin) * cell + lowest.x();
        const double y = (pixel.y() - kMargin) * cell + lowest.y();
        return Eigen::Vector3d(result.centroid + x * result.axisX + y * result.axisY);
    };
    for (const auto& chain : followBorders(closeMorphologically(raster))) {
        if (static_cast<int>(chain.size()) < 4 * minimumLength) continue;
        std::vector<LineSegment> contour;
        for (const auto& segment : segmentsFromContour(chain, minimumLength))
            contour.push_back({toSpace(segment.start), toSpace(segment.end)});
        if (!contour.empty()) result.contours.push_back(std::move(contour));
    }
    return true;
}

}  // namespace wltcl::core
