#pragma once

#include <optional>
#include <string>
#include <vector>

#include "wltcl/core/keypoints/edge_selection.h"
#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

struct CrossSectionSettings {
    double angleDegrees = 10.0;           // edges run within this of the longest line
    double maximumDistance = 3.5;         // and within this of it (Th_b)
    double minimumLengthFraction = 0.5;   // of the longest line, after fusion
    double levelTolerance = 0.15;         // two top edges differ by less than this in height
    double minimumWidth = 1.0;            // a compartment is at least this wide
    double maximumWidth = 2.8;            // and, with a vehicle's edges beside it, at most this
    double surfaceTolerance = 0.25;       // a wall or end plane this close to an edge refines it
    double endTolerance = 1.0;
    // When the floor is hidden (tall fences seen from one side) its top is taken this far above
    // the foot of the near wall, the bottom of the floor slab: a typical slab, not a measurement.
    double typicalFloorThickness = 0.12;
};

struct CrossSectionFit {
    std::optional<EdgeQuad> edges;  // top-left, bottom-left, bottom-right, top-right (cyclic)
    std::string bodyType = "fence";
    std::string failure;
    std::vector<std::string> evidence;  // which surfaces fixed which side, for the log
    std::vector<FaceEvidence> faces;    // left, right, bottom, top, front, rear (front along
                                        // the fit's own forward, before the cab end is known)
    std::vector<std::string> doubts;    // checks the box failed: it is not to be loaded by
};

// Our replacement for the paper's clustering, grouping and completion (algorithm.md 11-13),
// built for what a scanner 3.3 m up actually sees: the two fence tops are always visible, the
// near fence's inner foot and often the far one are not. The compartment is modelled as a box
// whose cross-section is fixed by the best evidence for each side: the top edges for the top
// and the sides, the floor plane for the bottom (the lowest long edges when no floor is seen),
// inner wall and end planes to refine the sides and ends, and the line extents for the ends.
// A roof plane between the top edges marks a box body (van), whose outer box is returned.
// points (the vehicle cloud) lets a van's roof be measured from all its points, including the
// sparse far ones that no plane region takes. scanner (where it stood, in the points' frame, when
// the site tells) lets the fit measure what a vehicle beside the truck hides from it.
CrossSectionFit fitCrossSection(const std::vector<LineSegment>& lines,
                                const std::vector<DetectedPlane>& planes, const PointList& points,
                                const CrossSectionSettings& settings,
                                const std::optional<Eigen::Vector3d>& scanner = std::nullopt);

}  // namespace wltcl::core
