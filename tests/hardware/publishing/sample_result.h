#pragma once

#include "wltcl/core/keypoints/locator_result.h"

namespace wltcl::hardware::testing {

// One located compartment for the publishing tests: K1 = (1, -2.5, 1.2) m, K8.z = 2.0 m, every
// corner different, so a word-order or offset mistake shows in the decoded values.
inline core::LocatorResult sampleResult() {
    core::LocatorResult result;
    result.status = core::LocateStatus::Located;
    for (int i = 0; i < 8; ++i)
        result.keyPoints[static_cast<std::size_t>(i)] = Eigen::Vector3d(1.0 + i, -2.5 + 0.25 * i, 1.2 + (i >= 4 ? 0.8 : 0.0));
    result.loadableRegion.centre = Eigen::Vector3d(4.5, -1.625, 1.6);
    result.loadableRegion.length = 6.0;
    result.loadableRegion.width = 2.3;
    result.loadableRegion.height = 0.8;
    result.loadableRegion.yawDegrees = -12.5;
    return result;
}

}  // namespace wltcl::hardware::testing
