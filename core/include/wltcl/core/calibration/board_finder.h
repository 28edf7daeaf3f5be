#pragma once

#include <vector>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

struct BoardFinderSettings {
    std::size_t minimumPoints = 300;
    double minimumSize = 0.4;          // metres across, in the plane
    double margin = 0.3;               // around each plane: the two half-sweeps of an
                                       // uncalibrated board lie apart
    double maximumAxisCosine = 0.9;    // floors and ceilings (normal along the axis) are skipped
};

// Calibration boards found without an operator: the large planar segments of the cloud
// assembled with the starting guess (the same region growing and merging as the localisation),
// each as a box with a margin; boxes that overlap (the two halves of one board) are merged.
std::vector<SelectionRegion> findCalibrationBoards(const Cloud& coarse, const BoardFinderSettings& settings = {});

}  // namespace wltcl::core
