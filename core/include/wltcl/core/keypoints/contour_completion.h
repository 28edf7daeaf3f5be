#pragma once

#include "wltcl/core/keypoints/edge_selection.h"

namespace wltcl::core {

// The paper's contour completion (algorithm.md 13.1): l1 stays; l2 is extended to l1's ends,
// l3 to l2's, l4 to l3's. Lines only extend, never shrink. With snapEnds, all four front ends
// then move to the frontmost plane across l1 and all rear ends to the rearmost (ours, a
// rectangular box).
EdgeQuad completeContour(EdgeQuad edges, bool snapEnds);

}  // namespace wltcl::core
