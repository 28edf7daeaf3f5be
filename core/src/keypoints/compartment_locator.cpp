#include "wltcl/core/keypoints/compartment_locator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "wltcl/core/common/stopwatch.h"
#include "wltcl/core/keypoints/cab_side.h"
#include "wltcl/core/keypoints/contour_completion.h"
#include "wltcl/core/keypoints/cross_section_fit.h"
#include "wltcl/core/keypoints/edge_selection.h"
#include "wltcl/core/keypoints/result_confidence.h"
#include "wltcl/core/keypoints/vehicle_levelling.h"
#include "wltcl/core/line_detection/input_preparation.h"
#include "wltcl/core/line_detection/line_detector.h"

namespace wltcl::core {
namespace {

// The quality figure halves at this box residual.
constexpr double kQualityResidual = 0.05;

LineDetectionSettings detectionSettingsFrom(const LocatorParameters& p) {
    LineDetectionSettings settings;
    settings.neighbours = p.neighbours;
    settings.growing.angleDegrees = p.regionAngleDegrees;
    settings.merging.angleDegrees = p.regionAngleDegrees;
    return settings;
}

std::vector<LineSegment> fuseAllPlanes(const std::vector<PlaneLines>& planes,
                                       const LocatorParameters& p) {
    std::vector<LineSegment> all;
    for (const auto& plane : planes) {
        std::vector<LineSegment> lines;
        for (const auto& contour : plane.contours) lines.insert(lines.end(), contour.begin(), contour.end());
        if (p.fusion) lines = fuseInPlaneLines(std::move(lines), plane.cellSize, p.fusionSettings);
        all.insert(all.end(), lines.begin(), lines.end());
    }
    return all;
}

Eigen::Vector3d frontHint(const PointList& points, const EdgeQuad& edges, CabDirection setting,
                          LocatorResult& result) {
    Eigen::Vector3d forward(edges[0].direction().x(), edges[0].direction().y(), 0.0);
    forward.normalize();
    if (forward.x() < 0.0) forward = -forward;
    const int fromPoints = cabSideFromPoints(points, edges, forward);
    if (setting != CabDirection::Automatic) {
        const int configured = setting == CabDirection::PlusX ? 1 : -1;
        result.frontEvidence = "site setting";
        result.frontFromEvidence = true;
        if (fromPoints != 0 && fromPoints != configured)
            result.warnings.push_back("the cab appears to be at the other end than the site setting says");
        return configured * forward;
    }
    if (fromPoints != 0) {
        result.frontEvidence = "cab points beyond the compartment end";
        result.frontFromEvidence = true;
        return fromPoints * forward;
    }
    // Cannot be told from the data: the end nearer the world origin is the front.
    const Eigen::Vector3d a = edges[0].start, b = edges[0].end;
    result.frontEvidence = "end nearer the world origin";
    const Eigen::Vector3d nearer = a.head<2>().norm() < b.head<2>().norm() ? a : b;
    const Eigen::Vector3d farther = nearer == a ? b : a;
    return (nearer - farther).normalized();
}

// Empty when the box can be a truck compartment, else why not.
std::string implausibility(const LoadableRegion& box, const KeyPoints& points, const PlausibilityLimits& limits) {
    char text[160];
    for (const auto& p : points)
        if (!p.allFinite()) return "no truck compartment: a corner is not a finite number";
    if (!std::isfinite(box.length) || !std::isfinite(box.width) || !std::isfinite(box.height))
        return "no truck compartment: its size is not a finite number";
    auto outside = [&](const char* what, double value, double low, double high) {
        std::snprintf(text, sizeof text, "no truck compartment: %s %.2f m is outside %.2f-%.2f m", what,
                      value, low, high);
        return std::string(text);
    };
    if (box.length < limits.minimumLength || box.length > limits.maximumLength)
        return outside("length", box.length, limits.minimumLength, limits.maximumLength);
    if (box.width < limits.minimumWidth || box.width > limits.maximumWidth)
        return outside("width", box.width, limits.minimumWidth, limits.maximumWidth);
    if (box.height < limits.minimumHeight || box.height > limits.maximumHeight)
        return outside("height", box.height, limits.minimumHeight, limits.maximumHeight);
    const double bottom = 0.25 * (points[0].z() + points[1].z() + points[2].z() + points[3].z());
    if (bottom < limits.minimumFloorHeight) {
        std::snprintf(text, sizeof text,
                      "no truck compartment: its bottom is %.2f m above the ground, below %.2f m "
                      "(is the cloud in the world frame?)",
                      bottom, limits.minimumFloorHeight);
        return text;
    }
    if (bottom > limits.maximumFloorHeight) {
        std::snprintf(text, sizeof text,
                      "no truck compartment: its bottom is %.2f m above the ground, above %.2f m (is the "
                      "lower part of the body hidden, by a vehicle in front of it?)",
                      bottom, limits.maximumFloorHeight);
        return text;
    }
    return {};
}

Eigen::Vector3d centroidOf(const PointList& points) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : points) sum += p.cast<double>();
    return points.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(points.size()));
}

// Two fits of one vehicle whose corners lie this far apart, as a share of the box's mean size,
// cannot both be right, and a result more than 5 % off is one a robot cannot load by.
constexpr double kFramesDisagreement = 0.05;

// The mean distance from each corner of one box to the nearest corner of the other, both ways
// (the two fits may have named front and rear differently).
double cornerDisagreement(const KeyPoints& a, const KeyPoints& b) {
    double sum = 0.0;
    for (const KeyPoints* from : {&a, &b}) {
        const KeyPoints& to = from == &a ? b : a;
        for (const auto& corner : *from) {
            double nearest = std::numeric_limits<double>::infinity();
            for (const auto& other : to) nearest = std::min(nearest, (corner - other).norm());
            sum += nearest;
        }
    }
    return sum / 16.0;
}

double meanSize(const KeyPoints& k) { return ((k[0] - k[3]).norm() + (k[0] - k[1]).norm() + (k[0] - k[4]).norm()) / 3.0; }

// The lines show the vehicle pitched, and the box was fitted in the world frame and along that
// slope. On a sloped bay the level fit's bands at one height (the rails', the floor's) lose the
// rails towards the ends and take cargo for an end; on a level body the slope can be a shadow's
// outline instead. Where the level fit is kept and the two boxes disagree by more than
// kFramesDisagreement, the result rests on the slope being unreal, which the cloud does not
// tell. (Where the fit along the slope is kept over a level fit that was withheld, the slope was
// seen on the box itself: on the development sets those results were right 16 times in 18.)
// Where both fits would be handed on, two boxes of one vehicle that disagree cannot both be
// right either. On wide development seeds 5101 and 5102 this withheld 6 results 5-56 % off and
// 3 right ones (the level fit kept); a fit along the slope handed on 0.76 m into a cab beside a
// level fit 1 % off (wide 5102/0175).
void withholdWhenFramesDisagree(LocatorResult& kept, const LocatorResult& rival, const ConfidenceSettings& settings) {
    // A rival box that failed a consistency check (a roof inside it) is no rival.
    if (!kept.located() || !(rival.located() || rival.uncertain()) || !rival.doubts.empty()) return;
    const double apart = cornerDisagreement(kept.keyPoints, rival.keyPoints);
    if (apart <= kFramesDisagreement * meanSize(kept.keyPoints)) return;
    char text[220];
    std::snprintf(text, sizeof text,
                  "the fit along the vehicle's slope and the level fit disagree: their corners are %.2f m apart "
                  "(the rails' and the floor's ends move with the frame)",
                  apart);
    withholdForDoubt(kept, text, settings);
}

// A result handed on beats one withheld, which beats a failure; among equals, the higher
// confidence wins.
bool betterSupported(const LocatorResult& candidate, const LocatorResult& current) {
    auto rank = [](const LocatorResult& r) { return r.located() ? 2 : r.uncertain() ? 1 : 0; };
    if (rank(candidate) != rank(current)) return rank(candidate) > rank(current);
    return candidate.confidence >= current.confidence;
}

void describeForDisplay(const std::vector<PlaneLines>& planes, LocatorResult& result) {
    for (const auto& plane : planes)
        result.planes.push_back({plane.centroid, plane.normal, plane.axisX, plane.extentX,
                                 plane.extentY, plane.extentCentre, plane.pointCount});
}

}  // namespace

CompartmentLocator::CompartmentLocator(LocatorParameters parameters)
    : parameters_(std::move(parameters)) {}

std::optional<EdgeQuad> CompartmentLocator::findEdges(LocatorResult& result, const FitInput& input,
                                                      double globalScale) const {
    if (parameters_.edgeMethod == EdgeMethod::CrossSection) {
        CrossSectionSettings settings = parameters_.crossSectionSettings;
        settings.angleDegrees = parameters_.edgeSettings.angleDegrees;
        settings.maximumDistance = parameters_.edgeSettings.maximumDistance;
        const CrossSectionFit fit = fitCrossSection(input.segments, input.planes, input.points, settings, input.scanner);
        result.reason = fit.failure;
        result.bodyType = fit.bodyType;
        result.evidence = fit.evidence;
        result.faces = fit.faces;
        result.doubts = fit.doubts;
        return fit.edges;
    }
    EdgeSelectionSettings settings = parameters_.edgeSettings;
    settings.duplicateDistance = std::max(settings.duplicateDistance, 10.0 * globalScale);
    const EdgeSelection selection = selectLongitudinalEdges(input.segments, settings);
    if (!selection.edges) {
        result.reason = selection.failure;
        return std::nullopt;
    }
    return parameters_.completion ? completeContour(*selection.edges, parameters_.snapEnds)
                                  : *selection.edges;
}

LocatorResult CompartmentLocator::locate(const Cloud& vehicleCloud) const {
    NullProgress progress;
    return locate(vehicleCloud, progress);
}

LocatorResult CompartmentLocator::locate(const Cloud& vehicleCloud, Progress& progress) const {
    return locate(vehicleCloud, std::nullopt, progress);
}

LocatorResult CompartmentLocator::locate(const Cloud& vehicleCloud, const std::optional<Eigen::Vector3d>& scannerInWorld,
                                         Progress& progress) const {
    LocatorResult result;
    Stopwatch watch;
    progress.report(0.0, "checking the cloud");
    const PreparedInput input =
        prepareInput(vehicleCloud, parameters_.minimumPoints, parameters_.voxelSize);
    result.pointsIn = input.pointsIn;
    result.pointsUsed = input.points.size();
    result.timingMs["input"] = watch.lapMs();

    progress.report(0.1, "detecting planes and lines");
    const LineDetection detection = detectLines(input.points, detectionSettingsFrom(parameters_), progress);
    for (const auto& [stage, ms] : detection.timingMs) result.timingMs[stage] = ms;
    watch.lapMs();
    describeForDisplay(detection.planes, result);

    progress.report(0.8, "locating the compartment");
    result.segments = fuseAllPlanes(detection.planes, parameters_);
    result.timingMs["fusion"] = watch.lapMs();
    auto finish = [&](LocatorResult& r) -> LocatorResult& {
        r.timingMs["keypoints"] = watch.lapMs();
        r.timingMs["total"] = watch.totalMs();
        progress.report(1.0, r.located() ? "located" : "no compartment found");
        return r;
    };
    if (detection.planes.empty()) {
        result.reason = "no plane found";
        return finish(result);
    }

    // The fit sees the vehicle standing level; the display keeps the world-frame geometry.
    const Eigen::Vector3d pivot = centroidOf(input.points);
    const VehicleLevelling levelling = parameters_.edgeMethod == EdgeMethod::CrossSection
                                           ? levellingFrom(result.segments, pivot)
                                           : VehicleLevelling{};
    if (!levelling.applied) {
        locateInLevelFrame(result, {input.points, result.segments, result.planes, scannerInWorld}, detection.globalScale);
        return finish(result);
    }
    // The lines' slope can also be a shadow's outline on a level body: the levelled fit is kept
    // only when its evidence is at least as good as the fit in the world frame.
    const LocatorResult unfitted = result;
    locateInLevelFrame(result, {input.points, result.segments, result.planes, scannerInWorld}, detection.globalScale);
    const auto fitLevelled = [&](const VehicleLevelling& frame, LocatorResult& out) {
        out = unfitted;
        const PointList points = transformed(input.points, frame.levelFromWorld);
        std::optional<Eigen::Vector3d> scannerLevel;
        if (scannerInWorld) scannerLevel = frame.levelFromWorld * *scannerInWorld;
        locateInLevelFrame(out, {points, transformed(unfitted.segments, frame.levelFromWorld),
                                 transformed(unfitted.planes, frame.levelFromWorld), scannerLevel},
                           detection.globalScale);
        // A fence's rails lie level in the body's own frame; left sloping, they measure what the
        // lines' slope missed.
        if (out.bodyType != "fence" || !(out.located() || out.uncertain())) return std::optional<double>{};
        const auto rails = railsSlopeDegrees(points, out.keyPoints, frame.heading);
        return rails && std::abs(*rails) > kRailsSlopeShowsPitch ? rails : std::optional<double>{};
    };
    LocatorResult levelled;
    VehicleLevelling frame = levelling;
    if (const auto railsSlope = fitLevelled(frame, levelled)) {
        // A fit in a frame its own rails refute is no rival: where the lines mislead, it loses
        // the rails and disagrees with the world fit whether that is right or not.
        const auto keepWorldFit = [&](const char* why) -> LocatorResult& {
            result.evidence.insert(result.evidence.begin(), why);
            return finish(result);
        };
        const double linesPitch = frame.pitchDegrees;
        frame = levellingByPitch(frame.heading, linesPitch + *railsSlope, pivot);
        char text[240];
        if (std::abs(frame.pitchDegrees) < kMinimumPitchDegrees) {
            std::snprintf(text, sizeof text,
                          "fitted in the world frame: levelled by the lines' slope (%+.1f deg), the top rails would "
                          "slope by %+.1f deg, so the body stands level within %.1f deg",
                          linesPitch, *railsSlope, kMinimumPitchDegrees);
            return keepWorldFit(text);
        }
        if (fitLevelled(frame, levelled)) {
            std::snprintf(text, sizeof text,
                          "fitted in the world frame: levelled by the lines' slope (%+.1f deg) or by the top rails' "
                          "(%+.1f deg), the rails are left sloping, so neither is the body's",
                          linesPitch, frame.pitchDegrees);
            return keepWorldFit(text);
        }
        std::snprintf(text, sizeof text,
                      "levelled by the top rails: the lines' slope (%+.1f deg) left them sloping by %+.1f deg",
                      linesPitch, *railsSlope);
        levelled.evidence.insert(levelled.evidence.begin(), text);
    }
    returnToWorld(levelled, frame);
    if (betterSupported(levelled, result)) {
        // Handed on by both fits, the two boxes must agree: which one is right, the cloud
        // does not tell.
        if (result.located()) withholdWhenFramesDisagree(levelled, result, parameters_.confidence);
        result = std::move(levelled);
        return finish(result);
    }
    withholdWhenFramesDisagree(result, levelled, parameters_.confidence);
    return finish(result);
}

void CompartmentLocator::locateInLevelFrame(LocatorResult& result, const FitInput& input, double globalScale) const {
    std::optional<EdgeQuad> found = findEdges(result, input, globalScale);
    if (!found) return;
    const EdgeQuad edges = *found;
    result.contourLines = edges;
    result.hasContourLines = true;

    const Eigen::Vector3d hint = frontHint(input.points, edges, parameters_.cabDirection, result);
    result.vehicleAxes = vehicleAxesFrom(edges[0].direction(), hint);
    const LabelledKeyPoints labelled = labelKeyPoints(edges, result.vehicleAxes);
    if (!labelled.points) {
        result.reason = labelled.failure;
        return;
    }
    result.keyPoints = *labelled.points;
    const LoadableRegion box = loadableRegionOf(result.keyPoints, result.vehicleAxes, {});
    result.boxResidual = boxResidual(result.keyPoints, box, result.vehicleAxes);
    if (const std::string why = implausibility(box, result.keyPoints, parameters_.limits); !why.empty()) {
        result.reason = why;
        return;
    }
    result.quality = 1.0 / (1.0 + result.boxResidual / kQualityResidual);
    result.loadableRegion =
        loadableRegionOf(result.keyPoints, result.vehicleAxes, parameters_.regionSettings);
    result.status = LocateStatus::Located;
    assessConfidence(result, hint.dot(edges[0].direction()) > 0.0, parameters_.confidence);
}

}  // namespace wltcl::core
