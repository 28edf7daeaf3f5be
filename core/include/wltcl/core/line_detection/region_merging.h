#pragma once

#include <vector>

#include "wltcl/core/line_detection/region_growing.h"

namespace wltcl::core {

struct RegionMergingSettings {
    double angleDegrees = 19.0;            // delta, as for growing
    std::size_t minimumAdjacency = 3;      // unique mutual neighbours that make two patches adjacent
    std::size_t maximumPlanePoints = 600'000;
    std::size_t minimumPlanePoints = 100;  // planes must have more than this
};

// Merges adjacent, coplanar patches into planes (algorithm.md section 5): robust patch normals
// and scales, mutual-k-NN adjacency, breadth-first merging with the starter's normal.
std::vector<Region> mergeRegions(const PointList& points, const PointFeatures& features,
                                 const std::vector<Region>& patches,
                                 const RegionMergingSettings& settings, const Progress& progress);

// The median that the reference gets wrong for even counts (section 16.5): for even n, the mean
// of the two middle values. Reorders values.
double median(std::vector<double>& values);

}  // namespace wltcl::core
