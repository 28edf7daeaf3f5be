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

}  // namespace

void assessConfidence(LocatorResult& result, bool frontAlongFit, const ConfidenceSettings& settings) {
    if (!frontAlongFit) nameInVehicleFrame(result.faces);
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
