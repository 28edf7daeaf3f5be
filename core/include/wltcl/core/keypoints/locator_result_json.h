#pragma once

#include <string>

#include "wltcl/core/keypoints/locator_result.h"

namespace wltcl::core {

// The result as the JSON document of the `wltcl-cli locate` contract (metres, world frame).
std::string locatorResultToJson(const LocatorResult& result, bool includeSegments = true);

}  // namespace wltcl::core
