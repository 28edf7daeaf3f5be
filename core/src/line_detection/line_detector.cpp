#include "wltcl/core/line_detection/line_detector.h"

#include "wltcl/core/common/stopwatch.h"
#include "wltcl/core/line_detection/structural_filter.h"

namespace wltcl::core {

LineDetection detectLines(const PointList& points, const LineDetectionSettings& settings,
                          const Progress& progress) {
    LineDetection detection;
    Stopwatch watch;
    const PointFeatures features = computePointFeatures(points, settings.neighbours, progress);
    detection.globalScale = features.globalScale;
    detection.timingMs["point_features"] = watch.lapMs();

    const auto patches = growRegions(points, features, settings.growing, progress);
    detection.timingMs["region_growing"] = watch.lapMs();

    detection.planeRegions = mergeRegions(points, features, patches, settings.merging, progress);
    detection.timingMs["region_merging"] = watch.lapMs();

    const auto planeCount = static_cast<std::int64_t>(detection.planeRegions.size());
    std::vector<PlaneLines> planes(detection.planeRegions.size());
    std::vector<std::uint8_t> usable(planes.size(), 0);
#pragma omp parallel for schedule(dynamic, 1)
    for (std::int64_t i = 0; i < planeCount; ++i) {
        const auto index = static_cast<std::size_t>(i);
        usable[index] = extractPlaneLines(points, features, detection.planeRegions[index], planes[index]);
    }
    for (std::size_t i = 0; i < planes.size(); ++i)
        if (usable[i]) detection.planes.push_back(std::move(planes[i]));
    detection.timingMs["plane_lines"] = watch.lapMs();
    throwIfCancelled(progress);

    removeStructuralOutliers(detection.planes, detection.globalScale);
    detection.timingMs["outlier_removal"] = watch.lapMs();
    return detection;
}

}  // namespace wltcl::core
