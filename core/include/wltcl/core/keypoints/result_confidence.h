#pragma once

#include <string>

#include "wltcl/core/keypoints/locator_result.h"

namespace wltcl::core {

// What the confidence of a located box rests on; docs/algorithm.md gives the reasons for the
// values.
struct ConfidenceSettings {
    // Below this the result is Uncertain: shown with its reason, never handed to the robot.
    double threshold = 0.55;
    // A face from a documented prior (the floor slab under a hidden floor) is worth this much
    // (face supports are set by the fit; this caps them).
    double frontGuessCap = 0.3;   // the cab end was guessed, not seen
    double doubtCap = 0.2;        // the box failed a consistency check
};

// Sets result.confidence from the faces' evidence, the cab-end evidence, the fit's doubts and
// the box residual, and turns a Located result below the threshold into Uncertain with the
// weakest evidence as its reason. Names the faces in the vehicle's frame (front = cab end).
void assessConfidence(LocatorResult& result, bool frontAlongFit, const ConfidenceSettings& settings);

// A check the box failed after its confidence was assessed (two fits that disagree, a hole in
// the sweep across the vehicle): the doubt is recorded, the confidence capped at doubtCap and a
// Located result withheld as Uncertain with the doubt as its reason.
void withholdForDoubt(LocatorResult& result, const std::string& doubt, const ConfidenceSettings& settings);

}  // namespace wltcl::core
