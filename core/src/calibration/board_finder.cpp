#include "wltcl/core/calibration/board_finder.h"

#include <algorithm>

#include "wltcl/core/line_detection/point_set_pca.h"
#include "wltcl/core/line_detection/region_merging.h"

namespace wltcl::core {
namespace {

bool overlaps(const SelectionRegion& a, const SelectionRegion& b) {
    return (a.low.array() <= b.high.array()).all() && (b.low.array() <= a.high.array()).all();
}

}  // namespace

std::vector<SelectionRegion> findCalibrationBoards(const Cloud& coarse, const BoardFinderSettings& settings) {
    const PreparedInput input = prepareInput(coarse, settings.minimumPoints);
    NullProgress progress;
    const PointFeatures features = computePointFeatures(input.points, 33, progress);
    const auto patches = growRegions(input.points, features, {}, progress);
    const auto planes = mergeRegions(input.points, features, patches, {}, progress);
    std::vector<SelectionRegion> boxes;
    for (const auto& plane : planes) {
        if (plane.size() < settings.minimumPoints) continue;
        const PointSetPca pca = analysePointSet(input.points, plane);
        if (std::abs(pca.normal().y()) > settings.maximumAxisCosine) continue;
        if (std::sqrt(pca.eigenvalues[1]) * 3.4 < settings.minimumSize) continue;  // +-1.7 sigma of a uniform square
        Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = Eigen::Vector3d::Constant(-1e300);
        for (const auto index : plane) {
            low = low.cwiseMin(input.points[index].cast<double>());
            high = high.cwiseMax(input.points[index].cast<double>());
        }
        boxes.push_back(SelectionRegion::box(low - Eigen::Vector3d::Constant(settings.margin),
                                             high + Eigen::Vector3d::Constant(settings.margin)));
    }
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < boxes.size() && !merged; ++j)
                if (overlaps(boxes[i], boxes[j])) {
                    boxes[i] = SelectionRegion::box(boxes[i].low.cwiseMin(boxes[j].low), boxes[i].high.cwiseMax(boxes[j].high));
                    boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
                    merged = true;
                }
    }
    std::sort(boxes.begin(), boxes.end(), [](const SelectionRegion& a, const SelectionRegion& b) {
        return std::atan2(a.low.z() + a.high.z(), a.low.x() + a.high.x()) <
               std::atan2(b.low.z() + b.high.z(), b.low.x() + b.high.x());
    });
    return boxes;
}

}  // namespace wltcl::core
