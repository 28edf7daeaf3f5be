#pragma once

#include <array>
#include <string>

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

}  // namespace wltcl::core
