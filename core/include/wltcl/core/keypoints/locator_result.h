#pragma once

#include <map>
#include <string>
#include <vector>

#include "wltcl/core/geometry/line_segment.h"
#include "wltcl/core/keypoints/keypoint_labelling.h"
#include "wltcl/core/keypoints/loadable_region.h"

namespace wltcl::core {

enum class LocateStatus { Located, Failed };

struct DetectedPlane {
    Eigen::Vector3d centroid;
    Eigen::Vector3d normal;
    Eigen::Vector3d principalAxis;  // in the plane, along its longest extent
    double length = 0.0;            // extent along principalAxis
    double width = 0.0;             // extent across it, in the plane
    Eigen::Vector3d extentCentre;   // centre of the length x width rectangle
    std::size_t pointCount = 0;
};

struct LocatorResult {
    LocateStatus status = LocateStatus::Failed;
    std::string reason;                     // why it failed, in words; empty when located
    std::string bodyType = "fence";         // "fence" (open compartment) or "box" (van body)
    KeyPoints keyPoints{};                  // K1..K8, kKeyPointLabels order, world frame
    EdgeQuad contourLines{};                // the 4 completed longitudinal edges l1..l4
    bool hasContourLines = false;           // also on a failure after the edges were found
    std::vector<LineSegment> segments;      // every 3-D segment after fusion, for display
    std::vector<DetectedPlane> planes;      // every plane kept, for display
    LoadableRegion loadableRegion;
    VehicleAxes vehicleAxes;
    std::string frontEvidence;              // how front was decided
    double boxResidual = 0.0;               // metres, RMS of key points from their box
    double quality = 0.0;                   // 1 for a perfect box, falling with boxResidual
    std::map<std::string, double> timingMs; // per stage and "total"
    std::size_t pointsIn = 0;
    std::size_t pointsUsed = 0;
    std::vector<std::string> warnings;
    std::vector<std::string> evidence;      // which surfaces fixed which side of the box

    bool located() const { return status == LocateStatus::Located; }
};

}  // namespace wltcl::core
