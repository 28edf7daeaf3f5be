#include "wltcl/core/keypoints/locator_result_json.h"

#include <nlohmann/json.hpp>

namespace wltcl::core {
namespace {

using Json = nlohmann::json;

Json toJson(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json toJson(const LineSegment& line) {
    return Json{{"start", toJson(line.start)}, {"end", toJson(line.end)}};
}

Json keyPointsJson(const KeyPoints& points) {
    Json list = Json::array();
    for (const auto& p : points) list.push_back(toJson(p));
    return list;
}

Json facesJson(const std::vector<FaceEvidence>& faces) {
    Json list = Json::array();
    for (const auto& face : faces) {
        Json entry = {{"face", face.face}, {"source", face.source}, {"support", face.support}, {"detail", face.detail}};
        if (face.nearWallPast > 0.0) entry["near_wall_past_m"] = face.nearWallPast;
        list.push_back(std::move(entry));
    }
    return list;
}

}  // namespace

const char* toString(LocateStatus status) {
    switch (status) {
        case LocateStatus::Located: return "ok";
        case LocateStatus::Uncertain: return "uncertain";
        case LocateStatus::Failed: return "failed";
    }
    return "failed";
}

std::string locatorResultToJson(const LocatorResult& result, bool includeSegments) {
    Json document;
    document["status"] = toString(result.status);
    document["reason"] = result.reason;
    document["frame"] = "world";
    document["body_type"] = result.bodyType;
    document["keypoints"] = Json::array();
    document["keypoint_labels"] = Json::array();
    document["lines"] = Json::array();
    for (const char* label : kKeyPointLabels) document["keypoint_labels"].push_back(label);
    document["confidence"] = result.confidence;
    document["faces"] = facesJson(result.faces);
    // An uncertain box is shown as a candidate, never under "keypoints", so that a script
    // reading the corners cannot take it for a result.
    if (result.uncertain()) document["candidate_keypoints"] = keyPointsJson(result.keyPoints);
    if (result.located()) {
        document["keypoints"] = keyPointsJson(result.keyPoints);
        const auto& box = result.loadableRegion;
        document["loadable_region"] = {{"centre", toJson(box.centre)}, {"length", box.length},
                                       {"width", box.width},           {"height", box.height},
                                       {"yaw_deg", box.yawDegrees},    {"pitch_deg", box.pitchDegrees},
                                       {"volume", box.volume}};
        document["front_evidence"] = result.frontEvidence;
        document["quality"] = result.quality;
        document["box_residual_m"] = result.boxResidual;
    } else {
        document["loadable_region"] = nullptr;
    }
    if (result.hasContourLines)
        for (const auto& line : result.contourLines) document["lines"].push_back(toJson(line));
    if (includeSegments) {
        document["segments"] = Json::array();
        for (const auto& line : result.segments) document["segments"].push_back(toJson(line));
        document["planes"] = Json::array();
        for (const auto& plane : result.planes)
            document["planes"].push_back({{"centroid", toJson(plane.centroid)},
                                          {"normal", toJson(plane.normal)},
                                          {"points", plane.pointCount}});
    }
    document["timing_ms"] = Json::object();
    for (const auto& [stage, ms] : result.timingMs) document["timing_ms"][stage] = ms;
    document["points_in"] = result.pointsIn;
    document["points_used"] = result.pointsUsed;
    document["warnings"] = result.warnings;
    document["evidence"] = result.evidence;
    return document.dump(2);
}

}  // namespace wltcl::core
