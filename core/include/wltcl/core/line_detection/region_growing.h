#pragma once

#include <cstdint>
#include <vector>

#include "wltcl/core/line_detection/point_features.h"

namespace wltcl::core {

using Region = std::vector<std::uint32_t>;  // point indices, no repeats

struct RegionGrowingSettings {
    double angleDegrees = 19.0;    // delta: starter normal vs candidate normal
    double radiusFactor = 50.0;    // regions stay within radiusFactor x starter scale
    std::size_t minimumSize = 30;  // smaller regions release their points
    double starterFraction = 0.9;  // only the flattest 90 % may start a region
};

// Grows small, compact planar patches with the reference semantics (algorithm.md section 4),
// with its starter-counted-twice bug fixed. Points in no region are simply absent.
std::vector<Region> growRegions(const PointList& points, const PointFeatures& features,
                                const RegionGrowingSettings& settings, const Progress& progress);

}  // namespace wltcl::core
