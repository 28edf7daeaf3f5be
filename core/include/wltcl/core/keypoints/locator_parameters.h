#pragma once

#include <filesystem>
#include <string>

#include "wltcl/core/keypoints/cross_section_fit.h"
#include "wltcl/core/keypoints/edge_selection.h"
#include "wltcl/core/keypoints/line_fusion.h"
#include "wltcl/core/keypoints/loadable_region.h"
#include "wltcl/core/keypoints/result_confidence.h"

namespace wltcl::core {

enum class CabDirection { Automatic, PlusX, MinusX };

// How the four longitudinal edges are found: our cross-section box fit (default), or the
// paper's clustering around the longest line, grouping and contour completion.
enum class EdgeMethod { CrossSection, Paper };

// What a truck compartment can measure; a box outside these is something else (a car, a wall,
// a pallet stack) and is reported as "no compartment" rather than handed to the robot.
struct PlausibilityLimits {
    double minimumLength = 3.0, maximumLength = 14.0;
    double minimumWidth = 1.4, maximumWidth = 2.8;
    double minimumHeight = 0.2, maximumHeight = 3.5;  // box vans stand up to 4 m
    double minimumFloorHeight = 0.4;  // compartment bottom above the ground (world z = 0)
    // No truck's compartment floor is higher (0.9-1.5 m); a bottom above it is the lower edge of
    // what was seen of a body whose lower part is hidden (a neighbour in front of it).
    double maximumFloorHeight = 1.7;
};

// Every tunable of the key-point localisation, defaults as in the paper (algorithm.md 14) or,
// where the paper is silent, as documented there. Loaded from JSON with --params.
struct LocatorParameters {
    int neighbours = 33;                // k, the query point included
    double regionAngleDegrees = 19.0;   // delta, for growing and merging
    double voxelSize = 0.015;           // metres; 0 keeps every point
    std::size_t minimumPoints = 200;    // below this the cloud is rejected as too small
    EdgeMethod edgeMethod = EdgeMethod::CrossSection;
    bool fusion = true;                 // WLTCL in-plane fusion (off: the "No Optimize" ablation)
    bool completion = true;             // paper method: contour completion (off: raw line ends)
    bool snapEnds = false;              // square the box ends after completion
    LineFusionSettings fusionSettings;
    EdgeSelectionSettings edgeSettings;
    CrossSectionSettings crossSectionSettings;
    LoadableRegionSettings regionSettings;
    PlausibilityLimits limits;
    ConfidenceSettings confidence;
    CabDirection cabDirection = CabDirection::Automatic;
};

// Reads parameters from a JSON object of flat keys (see docs/parameters.md). Unknown keys,
// wrong types and out-of-range values throw InputError naming the key and the file.
LocatorParameters parseLocatorParameters(const std::string& jsonText, const std::string& source);
LocatorParameters loadLocatorParameters(const std::filesystem::path& path);

// The parameters as the same flat JSON object, for results and reproducibility.
std::string locatorParametersToJson(const LocatorParameters& parameters);

}  // namespace wltcl::core
