#pragma once

#include <vector>

#include "wltcl/core/line_detection/plane_lines.h"

namespace wltcl::core {

// Removes planes whose lines show no dominant pair of directions and short lines that do not
// belong to the plane's structure (algorithm.md section 9, the reference's outliersRemoval).
// globalScale is S. Planes left without lines are removed.
void removeStructuralOutliers(std::vector<PlaneLines>& planes, double globalScale);

}  // namespace wltcl::core
