#include "wltcl/core/evaluation/site_evaluation.h"

#include <algorithm>
#include <random>

#include <nlohmann/json.hpp>

#include "wltcl/core/common/input_error.h"
#include "wltcl/core/io/atomic_file.h"
#include "wltcl/core/io/cloud_io.h"
#include "wltcl/core/keypoints/compartment_locator.h"
#include "wltcl/core/world_frame/parking_area.h"
#include "wltcl/core/world_frame/site_setup.h"

namespace wltcl::core {
namespace {

SiteSetupRequest requestFor(const SiteSurvey& survey) {
    SiteSetupRequest request;
    request.boards = survey.boxes;
    request.fit.nominalRadius = survey.yard.reflectorRadius;
    request.cropLowest = survey.yard.cropLowest;
    request.cropHighest = survey.yard.cropHighest;
    return request;
}

BoardEvaluation evaluateBoard(const SiteSurvey& survey, const SiteSetupRequest& request, std::size_t i) {
    BoardEvaluation board;
    board.stray = survey.stray[i];
    // What a perfect fit would use: the bright points on the true disc (and within the box).
    for (const auto index : pointsInRegion(survey.cloud, request.boards[i])) {
        const auto& p = survey.cloud[index];
        if (p.intensity < 150.0f) continue;
        const bool onBoard = (p.getVector3fMap().cast<double>() - survey.trueCentres[i]).norm() <= survey.yard.reflectorRadius + 0.01;
        (onBoard ? board.boardPoints : board.strayPoints) += 1;
    }
    try {
        const ReflectorFit fit = fitReflector(survey.cloud, request.boards[i], request.fit, "P" + std::to_string(i + 1));
        board.fitted = true;
        board.points = fit.pointCount;
        board.spacing = fit.spacing;
        board.error = (fit.centre - survey.trueCentres[i]).norm();
        Eigen::Vector3d sight = survey.trueCentres[i];  // from the scanner, the platform origin
        sight -= sight.dot(fit.normal) * fit.normal;
        board.errorAlongSight = (fit.centre - survey.trueCentres[i]).dot(sight.normalized());
        board.sigma = fit.uncertainty;
        board.warned = !fit.warnings.empty();
    } catch (const InputError& error) {
        board.refusal = error.what();
    }
    return board;
}

// The key points found in a crop of the scene through `worldFromPlatform`, back in the true
// world frame, scored against the truth.
bool locateThrough(const Cloud& scene, const Eigen::Isometry3d& worldFromPlatform, const ParkingArea& area,
                   const SiteSurvey& survey, const TruckTruth& truth, const LocatorParameters& parameters,
                   AddScore& score) {
    const Cloud vehicle = cropToParkingArea(scene, worldFromPlatform, area);
    LocatorResult result;
    try {
        result = CompartmentLocator(parameters).locate(vehicle);
    } catch (const InputError&) {
        return false;
    }
    if (!result.located()) return false;
    const Eigen::Isometry3d trueFromMeasured = survey.platformFromWorld.inverse() * worldFromPlatform.inverse();
    KeyPointSet keyPoints = result.keyPoints;
    for (auto& p : keyPoints) p = trueFromMeasured * p;
    score = scoreKeyPoints(keyPoints, truth.keyPoints, truth.forward, truth.length, truth.width, truth.height);
    return true;
}

void locateTruck(const SiteSurvey& survey, const Site& site, std::uint64_t seed, const LocatorParameters& parameters,
                 SiteEvaluation& evaluation) {
    std::mt19937_64 random(seed ^ 0xC2B2AE3D27D4EB4Full);
    const SizeClass size = std::array{SizeClass::Small, SizeClass::Medium, SizeClass::Large}[seed % 3];
    const TruckScene truck = makeTruckScene(size, BodyType::Fence, survey.yard, random);
    const Cloud scene = scanScene(truck, survey.scanner, survey.platformFromWorld, seed + 17);
    evaluation.endToEnd = true;
    evaluation.locatedThroughSite =
        locateThrough(scene, site.worldFromPlatform, site.parkingArea, survey, truck.truth, parameters, evaluation.throughSite);
    const ParkingArea trueArea{survey.yard.parkingLength, survey.yard.parkingWidth, site.parkingArea.lowest,
                               site.parkingArea.highest};
    evaluation.locatedThroughTruth = locateThrough(scene, survey.platformFromWorld.inverse(), trueArea, survey,
                                                   truck.truth, parameters, evaluation.throughTruth);
}

void writeSurvey(const SiteSurvey& survey, std::uint64_t seed, const std::filesystem::path& folder) {
    std::filesystem::create_directories(folder);
    const std::string stem = "site_" + std::to_string(seed);
    saveCloud(survey.cloud, folder / (stem + ".pcd"));
    nlohmann::json document = {{"seed", seed},
                               {"board_radius_m", survey.yard.reflectorRadius},
                               {"board_thickness_m", survey.yard.boardThickness},
                               {"board_edge_reflective", survey.yard.boardEdgeReflective},
                               {"stray_reflector", survey.stray}};
    for (std::size_t i = 0; i < 4; ++i) {
        const SelectionRegion& box = survey.boxes[i];
        document["reflector_boxes"].push_back({box.low.x(), box.low.y(), box.low.z(), box.high.x(), box.high.y(), box.high.z()});
        const Eigen::Vector3d& c = survey.trueCentres[i];
        document["reflector_centres"].push_back({c.x(), c.y(), c.z()});
    }
    writeTextAtomically(folder / (stem + ".json"), document.dump(2) + "\n");
}

}  // namespace

bool boardWithinTarget(const BoardEvaluation& board) {
    if (!board.fitted) return false;
    if (board.points >= 100) return board.error <= 0.01;
    return board.error <= std::max(0.5 * board.spacing, 0.02);
}

SiteEvaluation evaluateSite(std::uint64_t seed, const SiteEvaluationSettings& settings) {
    const SiteSurvey survey = makeSiteSurvey(seed, settings.survey);
    if (!settings.writeFolder.empty()) writeSurvey(survey, seed, settings.writeFolder);
    const SiteSetupRequest request = requestFor(survey);
    SiteEvaluation evaluation;
    evaluation.seed = seed;
    evaluation.boardRadius = survey.yard.reflectorRadius;
    evaluation.boardThickness = survey.yard.boardThickness;
    evaluation.boardEdgeReflective = survey.yard.boardEdgeReflective;
    for (std::size_t i = 0; i < 4; ++i) evaluation.boards[i] = evaluateBoard(survey, request, i);
    try {
        const SiteSetupResult result = setUpSite(survey.cloud, request);
        evaluation.built = true;
        evaluation.warnings = result.site.warnings;
        evaluation.lengthError = result.site.parkingArea.length - survey.yard.parkingLength;
        evaluation.widthError = result.site.parkingArea.width - survey.yard.parkingWidth;
        if (settings.endToEnd) locateTruck(survey, result.site, seed, settings.locator, evaluation);
    } catch (const InputError& error) {
        evaluation.refusal = error.what();
    }
    return evaluation;
}

SiteEvaluationSummary summariseSites(const std::vector<SiteEvaluation>& sites) {
    SiteEvaluationSummary summary;
    std::size_t site5 = 0, truth5 = 0;
    for (const auto& site : sites) {
        ++summary.sites;
        if (!site.built) {
            ++summary.refused;
            const bool everyBoardHasTen = std::all_of(site.boards.begin(), site.boards.end(),
                                                      [](const BoardEvaluation& b) { return b.boardPoints >= 10; });
            summary.refusedWithTenPoints += everyBoardHasTen;
        }
        for (const auto& board : site.boards) {
            ++summary.boards;
            if (board.stray) {
                ++summary.strayBoards;
                summary.strayRight += !board.fitted || boardWithinTarget(board);
            }
            if (!board.fitted) continue;
            const bool dense = board.points >= 100;
            (dense ? summary.denseBoards : summary.sparseBoards) += 1;
            (dense ? summary.denseWithinCentimetre : summary.sparseWithinTarget) += boardWithinTarget(board);
            double& worst = dense ? summary.maximumDenseError : summary.maximumSparseError;
            worst = std::max(worst, board.error);
            summary.beyondThreeSigma += board.error > 3.0 * board.sigma;
        }
        if (site.endToEnd) {
            ++summary.endToEnd;
            site5 += site.locatedThroughSite && site.throughSite.correctByLabelAt(0.05);
            truth5 += site.locatedThroughTruth && site.throughTruth.correctByLabelAt(0.05);
        }
    }
    if (summary.endToEnd > 0) {
        summary.correct5ThroughSite = static_cast<double>(site5) / static_cast<double>(summary.endToEnd);
        summary.correct5ThroughTruth = static_cast<double>(truth5) / static_cast<double>(summary.endToEnd);
    }
    return summary;
}

}  // namespace wltcl::core
