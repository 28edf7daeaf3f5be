#pragma once

#include <array>
#include <cstdint>

#include "wltcl/core/common/point_types.h"
#include "wltcl/core/simulation/truck_scene.h"
#include "wltcl/core/world_frame/selection_region.h"

namespace wltcl::core {

// How a commissioning sweep of an empty bay is simulated (issue 13): the wide bay of issue 11
// (15-18 x 4-5 m, boards of 0.15-0.20 m radius, one size per site, the scanner 1-4 m beside a
// long side), the standard sweep plus, around each board, the finest sweep the Lakibeam does.
struct SiteSurveySettings {
    bool detailSweeps = true;      // 0.1 x 0.1 deg within detailReach of each board
    double detailReach = 1.0;      // metres around each board's centre
    double detailStepDegrees = 0.1;
    double strayShare = 0.0;       // share of boards with a stray reflective object in their box
};

struct SiteSurvey {
    YardSettings yard;
    ScannerSettings scanner;
    Eigen::Isometry3d platformFromWorld = Eigen::Isometry3d::Identity();
    TruckScene bay;                               // the empty bay (ground, boards, clutter)
    Cloud cloud;                                  // platform frame: every sweep accumulated
    std::array<Eigen::Vector3d, 4> trueCentres;   // board top-face centres, platform frame
    std::array<SelectionRegion, 4> boxes;         // as the engineer drags them, platform frame
    std::array<bool, 4> stray{};                  // a stray reflector lies inside this box
};

// One site for the seed; everything about it depends only on the seed and the settings.
SiteSurvey makeSiteSurvey(std::uint64_t seed, const SiteSurveySettings& settings = {});

// The slow sweep across one spot: the platform and beam angle windows whose rays pass within
// `reach` of the ground point, at `stepDegrees` in both. The window keeps the beam on the side
// the platform angle of the spot's centre chooses, so it never folds over the blind sector.
ScannerSettings detailSweepAround(const ScannerSettings& scanner, const Eigen::Vector3d& worldPoint, double reach,
                                  double stepDegrees);

}  // namespace wltcl::core
