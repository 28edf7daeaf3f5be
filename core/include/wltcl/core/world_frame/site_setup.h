#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/world_frame/reflector_fit.h"
#include "wltcl/core/world_frame/selection_region.h"
#include "wltcl/core/world_frame/site_file.h"
#include "wltcl/core/world_frame/world_frame.h"

namespace wltcl::core {

// What the commissioning engineer gives: where the four boards P1..P4 are in a scene sweep,
// and the height band of the crop.
struct SiteSetupRequest {
    std::array<SelectionRegion, 4> boards;
    ReflectorFitSettings fit;
    double cropLowest = 0.3, cropHighest = 4.0;
    std::string calibrationId = "uncalibrated";
};

struct SiteSetupResult {
    Site site;
    std::array<ReflectorFit, 4> fits;
    WorldFrame frame;
};

// Fits the four boards, builds the world frame and the parking area, and collects every
// warning. Throws InputError naming the board (or the crop band) when something is wrong.
SiteSetupResult setUpSite(const Cloud& scene, const SiteSetupRequest& request);

// The same for a scene shown in another frame (the GUI turns the platform frame so its rotation
// axis points up on screen): boards are selected in `viewFromPlatform * scene`, the site comes
// back in the platform frame.
SiteSetupResult setUpSite(const Cloud& viewScene, const SiteSetupRequest& request, const Eigen::Isometry3d& viewFromPlatform);

// The platform frame turned so its y axis (the rotation axis, up) becomes z: the orientation
// the 3-D view's presets expect.
Eigen::Isometry3d zUpFromPlatform();

// Indices of the points inside a selection region, in cloud order.
std::vector<std::size_t> pointsInRegion(const Cloud& cloud, const SelectionRegion& region);

}  // namespace wltcl::core
