#pragma once

#include <map>
#include <string>
#include <vector>

#include "wltcl/core/geometry/line_segment.h"
#include "wltcl/core/keypoints/keypoint_labelling.h"
#include "wltcl/core/keypoints/loadable_region.h"

namespace wltcl::core {

// Located: handed to the robot. Uncertain: a box was found but the evidence is too thin to
// load by (the reason says why); it is shown, never published as a result. Failed: no box.
enum class LocateStatus { Located, Uncertain, Failed };

const char* toString(LocateStatus status);

// Where one face of the compartment box came from, and how well the cloud supports it.
struct FaceEvidence {
    std::string face;          // left, right, bottom, top, front, rear
    std::string source;        // plane, edge, points, prior
    std::string detail;        // in words, for the log
    double support = 0.0;      // 0..1: share of the face's expected evidence found in the cloud
    // An end that would be told better by what only a rear can be (cargo against the end rather
    // than a cab, a side wall ending there rather than running on along a cab) is worth this,
    // described so, once the cab is known to stand beyond the other end: a truck has one cab.
    double supportAwayFromTheCab = 0.0;
    std::string detailAwayFromTheCab;
    // Ends of an open body: how far the near side wall runs on unbroken past this end. Along a
    // cab as wide as the fences it may; past the rear, where the body ends, it does not.
    double nearWallPast = 0.0;
};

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
    bool frontFromEvidence = false;         // the cab was seen or the site fixes it
    double boxResidual = 0.0;               // metres, RMS of key points from their box
    double quality = 0.0;                   // 1 for a perfect box, falling with boxResidual
    double confidence = 0.0;                // 0..1 from the faces' evidence; below the
                                            // threshold the result is Uncertain
    std::vector<FaceEvidence> faces;        // one per face of the box, when a box was found
    std::vector<std::string> doubts;        // checks the box failed, each lowering confidence
    std::map<std::string, double> timingMs; // per stage and "total"
    std::size_t pointsIn = 0;
    std::size_t pointsUsed = 0;
    std::vector<std::string> warnings;
    std::vector<std::string> evidence;      // which surfaces fixed which side of the box

    bool located() const { return status == LocateStatus::Located; }
    bool uncertain() const { return status == LocateStatus::Uncertain; }
};

}  // namespace wltcl::core
