#pragma once

#include <vector>

#include "wltcl/core/geometry/line_segment.h"

namespace wltcl::core {

struct LineFusionSettings {
    double distanceRatio = 0.1;         // |d_Li - d_Lj| / d_mag must stay below this
    double perpendicularFactor = 4.0;   // both endpoints within this x plane scale of L_i's line
    double magnitude = 5.0;             // d_mag, fixed (the reference's first-point norm depends
                                        // on point order and frame, section 16.8)
    bool searchAdjacentBins = false;    // also fuse with lines one latitude bin away
};

// WLTCL's in-plane fusion (algorithm.md section 10): collinear pieces of one plane's outline,
// broken by occlusions or fence gaps, become one segment spanning the farthest endpoints,
// projected onto the longer piece. There is deliberately no gap limit. planeScale is s_k = g.
std::vector<LineSegment> fuseInPlaneLines(std::vector<LineSegment> lines, double planeScale,
                                          const LineFusionSettings& settings);

// Latitude bin of a direction: asin(|u_z|) in 6 degree bins, clamped to 0..14 (section 16.9).
int latitudeBin(const Eigen::Vector3d& direction);

}  // namespace wltcl::core
