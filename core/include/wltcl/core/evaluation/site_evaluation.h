#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "wltcl/core/common/progress.h"
#include "wltcl/core/evaluation/add_metric.h"
#include "wltcl/core/keypoints/locator_parameters.h"
#include "wltcl/core/simulation/site_survey.h"

namespace wltcl::core {

// One board of a simulated site: what the fit said against where the board truly is.
struct BoardEvaluation {
    bool fitted = false;
    std::string refusal;     // why the fit refused the board
    std::size_t boardPoints = 0;  // bright points the sweep put on the true board
    std::size_t points = 0;  // bright board points the fit used
    double spacing = 0.0;    // their median spacing, m
    double error = 0.0;      // distance of the fitted centre from the true one, m
    double errorAlongSight = 0.0;  // its part along the line of sight (+ away from the scanner), m
    double sigma = 0.0;      // the fit's own standard deviation of the centre, m
    bool stray = false;      // a stray reflector was placed beside this board
    std::size_t strayPoints = 0;  // bright points of it the box held
    bool warned = false;     // the fit warned about this board
};

// The site as the engineer would commission it, and, when asked, a truck located through it.
struct SiteEvaluation {
    std::uint64_t seed = 0;
    double boardRadius = 0.0, boardThickness = 0.0;  // the site's boards, as drawn
    bool boardEdgeReflective = false;
    bool built = false;            // a site file came out
    std::string refusal;           // why not
    std::array<BoardEvaluation, 4> boards;
    std::vector<std::string> warnings;
    double lengthError = 0.0;      // parking area length and width against the truth, m
    double widthError = 0.0;
    bool endToEnd = false;         // a truck was scanned and located through the site
    bool locatedThroughSite = false, locatedThroughTruth = false;
    AddScore throughSite;          // located in the crop of the measured site
    AddScore throughTruth;         // located in the crop of the true frame
};

struct SiteEvaluationSettings {
    SiteSurveySettings survey;
    bool endToEnd = false;
    LocatorParameters locator;
    // When set, each site's sweep goes there as site_<seed>.pcd with site_<seed>.json (the boxes,
    // the radius and the true centres, platform frame), to replay with `wltcl-cli site`.
    std::filesystem::path writeFolder;
};

// Commissions the simulated site of `seed` as a user would (the boxes, the known radius, every
// sweep accumulated) and scores each board; with endToEnd, parks a truck of the wide population
// in the bay, scans it with the standard sweep and locates it through the measured site and
// through the true frame.
SiteEvaluation evaluateSite(std::uint64_t seed, const SiteEvaluationSettings& settings);

struct SiteEvaluationSummary {
    std::size_t sites = 0, refused = 0, refusedWithTenPoints = 0;
    std::size_t boards = 0, denseBoards = 0, denseWithinCentimetre = 0;
    std::size_t sparseBoards = 0, sparseWithinTarget = 0;  // 10-99 points: within max(spacing/2, 2 cm)
    std::size_t beyondThreeSigma = 0;
    std::size_t strayBoards = 0, strayRight = 0;           // stray: right (target met) or refused
    double maximumDenseError = 0.0, maximumSparseError = 0.0;
    std::size_t endToEnd = 0;
    double correct5ThroughSite = 0.0, correct5ThroughTruth = 0.0;  // by label
};

SiteEvaluationSummary summariseSites(const std::vector<SiteEvaluation>& sites);

// Whether a fitted board meets issue 13's accuracy target for its point count.
bool boardWithinTarget(const BoardEvaluation& board);

}  // namespace wltcl::core
