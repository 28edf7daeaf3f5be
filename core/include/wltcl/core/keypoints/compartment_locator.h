#pragma once

#include <optional>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/common/progress.h"
#include "wltcl/core/keypoints/locator_parameters.h"
#include "wltcl/core/keypoints/locator_result.h"
#include "wltcl/core/line_detection/input_preparation.h"

namespace wltcl::core {

// From a vehicle cloud in the world frame (z up, ground at 0, cropped to the vehicle) to the 8
// key points of the compartment and its loadable region. The whole pipeline of algorithm.md,
// sections 2-13. A cloud without a compartment gives status Failed with the reason; bad input
// (too few usable points) throws InputError; a cancel throws Cancelled.
class CompartmentLocator {
public:
    explicit CompartmentLocator(LocatorParameters parameters = {});

    LocatorResult locate(const Cloud& vehicleCloud, Progress& progress) const;
    LocatorResult locate(const Cloud& vehicleCloud) const;
    // scannerInWorld: where the scanner stood (the site's platform origin). With it the locator
    // measures what a vehicle beside the truck hides; without it, it judges from the points.
    LocatorResult locate(const Cloud& vehicleCloud, const std::optional<Eigen::Vector3d>& scannerInWorld,
                         Progress& progress) const;

    const LocatorParameters& parameters() const { return parameters_; }

private:
    // What the key-point stage works on: the vehicle's points and the lines and planes found
    // in them, in a frame where the vehicle stands level.
    struct FitInput {
        const PointList& points;
        const std::vector<LineSegment>& segments;
        const std::vector<DetectedPlane>& planes;
        std::optional<Eigen::Vector3d> scanner;
    };
    // From the edges to a located (or uncertain) result, or a failure with its reason.
    void locateInLevelFrame(LocatorResult& result, const FitInput& input, double globalScale) const;
    // The four edges by the configured method; on failure sets result.reason.
    std::optional<EdgeQuad> findEdges(LocatorResult& result, const FitInput& input, double globalScale) const;

    LocatorParameters parameters_;
};

}  // namespace wltcl::core
