#pragma once

#include <map>
#include <string>
#include <vector>

#include "wltcl/core/common/progress.h"
#include "wltcl/core/line_detection/plane_lines.h"
#include "wltcl/core/line_detection/region_merging.h"

namespace wltcl::core {

struct LineDetectionSettings {
    int neighbours = 33;
    RegionGrowingSettings growing;
    RegionMergingSettings merging;
};

struct LineDetection {
    std::vector<PlaneLines> planes;       // after structural outlier removal
    std::vector<Region> planeRegions;     // the merged planes' point indices, for display
    double globalScale = 0.0;             // S
    std::map<std::string, double> timingMs;
};

// Planes and their outline segments from a prepared cloud: per-point PCA, region growing,
// region merging, per-plane contours and segments, structural outlier removal
// (algorithm.md sections 3-9).
LineDetection detectLines(const PointList& points, const LineDetectionSettings& settings,
                          const Progress& progress);

}  // namespace wltcl::core
