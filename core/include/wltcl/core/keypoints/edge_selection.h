#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "wltcl/core/geometry/line_segment.h"

namespace wltcl::core {

struct EdgeSelectionSettings {
    double angleDegrees = 10.0;      // Th_a: a longitudinal edge is within this of l_max
    double maximumDistance = 3.5;    // Th_b: and its midpoint this close to l_max's line
    double duplicateDistance = 0.2;  // d_min: closer than this to a chosen line is the same edge
};

// The four longitudinal compartment edges in cyclic order around the cross-section
// (l1 -> l2 -> l3 -> l4), all oriented like l1.
using EdgeQuad = std::array<LineSegment, 4>;

struct EdgeSelection {
    std::optional<EdgeQuad> edges;
    std::string failure;  // set when edges is empty
};

// Clusters the lines around the longest one (algorithm.md section 11: the parallel test the
// right way round, a distance bound and a duplicate guard) and groups the four into l1..l4
// (section 12).
EdgeSelection selectLongitudinalEdges(std::vector<LineSegment> lines,
                                      const EdgeSelectionSettings& settings);

}  // namespace wltcl::core
