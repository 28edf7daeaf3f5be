#pragma once

#include <vector>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/keypoints/locator_result.h"

namespace wltcl::core {

// Which detected plane each point lies on, for colouring the cloud by plane segment: the plane
// whose rectangle (length x width around its extent centre) holds the point within `tolerance`
// of its surface; the nearest when several do; -1 for none.
std::vector<int> planeLabels(const Cloud& cloud, const std::vector<DetectedPlane>& planes, double tolerance = 0.05);

}  // namespace wltcl::core
