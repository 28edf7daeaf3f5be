#include "wltcl/core/keypoints/result_confidence.h"

#include <algorithm>
#include <cstdio>

namespace wltcl::core {
namespace {

// The fit names front, rear, left and right along its own direction; the labelling may have
// found the cab at the other end.
void nameInVehicleFrame(std::vector<FaceEvidence>& faces) {
    for (auto& face : faces) {
        if (face.face == "front") face.face = "rear";
        else if (face.face == "rear") face.face = "front";
        else if (face.face == "left") face.face = "right";
        else if (face.face == "right") face.face = "left";
    }
}

// "uncertain (confidence 0.40 below 0.55): " and why.
std::string uncertainReason(double confidence, const ConfidenceSettings& settings, const std::string& why) {
    char text[80];
    std::snprintf(text, sizeof text, "uncertain (confidence %.2f below %.2f): ", confidence, settings.threshold);
    return text + why;
}

// Past the rear the body ends: a near wall running on past it by more than a gate's thickness
// and the scatter of the rails' last points (0.1 m each) and a far scan line's spacing means
// the compartment goes on (cargo against the end, the far end thinned out). Along a cab as wide
// as the fences a wall may run on, so this holds only once the cab is known to stand at the
// front. On the development trucks the wall ran on past right rears by at most 0.16 m, and by
// about as much as the rear was off everywhere else.
constexpr double kWallPastTheRear = 0.3;
constexpr double kWallPastTheRearSupport = 0.4;

// Once the cab is known to stand at the front, the rear is weighed by what only a rear can be:
// an end that is either the cab or cargo against the end is cargo, a side wall ending there
// does not run on along a cab.
void weighTheRearAwayFromTheCab(LocatorResult& result) {
    if (!result.frontFromEvidence) return;
    for (auto& face : result.faces) {
        if (face.face != "rear") continue;
        if (face.supportAwayFromTheCab > face.support) {
            face.support = face.supportAwayFromTheCab;
            face.detail = face.detailAwayFromTheCab + " (" + result.frontEvidence + ")";
        }
        if (face.nearWallPast > kWallPastTheRear && face.support > kWallPastTheRearSupport) {
            char text[120];
            std::snprintf(text, sizeof text, ", with the near wall running on %.1f m past it", face.nearWallPast);
            face.detail += text;
            face.support = kWallPastTheRearSupport;
        }
    }
}

}  // namespace

void assessConfidence(LocatorResult& result, bool frontAlongFit, const ConfidenceSettings& settings) {
    if (!frontAlongFit) nameInVehicleFrame(result.faces);
    weighTheRearAwayFromTheCab(result);
    double confidence = result.quality;
    std::string weakest = "the box's corners are far from a box";
    char text[200];
    for (const auto& face : result.faces) {
        if (face.source.empty() || face.support >= confidence) continue;
        confidence = face.support;
        std::snprintf(text, sizeof text, "the %s rests on %s (%s), support %.2f", face.face.c_str(),
                      face.detail.c_str(), face.source.c_str(), face.support);
        weakest = text;
    }
    if (!result.frontFromEvidence && confidence > settings.frontGuessCap) {
        confidence = settings.frontGuessCap;
        weakest = "the cab end cannot be told from the cloud (no cab beyond either end); the site "
                  "can fix the cab direction";
    }
    if (!result.doubts.empty() && confidence > settings.doubtCap) {
        confidence = settings.doubtCap;
        weakest = result.doubts.front();
    }
    result.confidence = confidence;
    if (result.located() && confidence < settings.threshold) {
        result.status = LocateStatus::Uncertain;
        result.reason = uncertainReason(confidence, settings, weakest);
    }
}

void withholdForDoubt(LocatorResult& result, const std::string& doubt, const ConfidenceSettings& settings) {
    result.doubts.push_back(doubt);
    result.confidence = std::min(result.confidence, settings.doubtCap);
    if (!result.located()) return;
    result.status = LocateStatus::Uncertain;
    result.reason = uncertainReason(result.confidence, settings, doubt);
}

}  // namespace wltcl::core
